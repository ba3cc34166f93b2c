# jointgen import, remove and check from the command line (cmake -P; JOINTGEN, PYTHON, GOLDEN (the
# golden tests' folder), XMCF (the xMCF suite), OUT):
#  - the xMCF suite's bolt.xml on plates under its point: one bolt realized (no size given: the
#    default M6), the two others at the same point refused as overlapping (exit 1, the report
#    says both); spotweld.xml likewise, its 5.6 mm weld not in the database; rivet.xml: every
#    connection unsupported (exit 1); an invalid file: exit 2, its file:line named, nothing written;
#  - a CSV import of the golden lap plates (exit 0), then `remove --id 2`: the master deck and the
#    report lose joint 2, its file goes, `check` passes on the two left; a joint that is not there
#    is an input error; a master deck edited by hand fails `check` (exit 1); with --shared-meshes
#    the removed joint's mesh file goes too and `check` passes.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${PYTHON} ${GOLDEN}/make_decks.py ${OUT} --xmcf-plates RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_decks.py --xmcf-plates: exit ${rc}")
endif()
set(plates ${OUT}/xmcf_plates/xmcf_plates.k)
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/CliChecks.cmake)
function(run_jointgen expect)
  run_checked(${expect} ${JOINTGEN} ${ARGN})
  set(output "${output}" PARENT_SCOPE)
endfunction()

run_jointgen(1 import ${plates} ${XMCF}/valid/bolt.xml --resolution coarse -o ${OUT}/bolts.k)
file(READ ${OUT}/bolts.connections.csv report)
expect_match("${report}" "1,bolt,M6,12.1058,37.1065,0.881963,2;1,realized,\"no size given: M6 used" "bolt.xml report")
expect_match("${report}" "3,bolt,M6,[^\n]*,failed,\"no size given: M6 used; its patch \\(radius 9.5 mm\\) overlaps joint 1's" "bolt.xml report")
expect_match("${output}" "bolt.xml:23: error: bolt M6 2: no size given: M6 used; its patch" "bolt.xml messages")
run_jointgen(1 import ${plates} ${XMCF}/valid/spotweld.xml --resolution coarse -o ${OUT}/welds.k)
file(READ ${OUT}/welds.connections.csv report)
expect_match("${report}" "1,weld,6,[^\n]*,realized," "spotweld.xml report")
expect_match("${report}" "2,weld,5.6,[^\n]*,failed,\"no weld of size 5.6 in the joint database \\(it has 3, 4, 5, 6, 7\\)\"" "spotweld.xml report")
run_jointgen(1 import ${plates} ${XMCF}/valid/rivet.xml -o ${OUT}/rivets.k)
file(READ ${OUT}/rivets.connections.csv report)
expect_match("${report}" "0,rivet,,12.1058,37.1065,0.881963,,unsupported," "rivet.xml report")
run_jointgen(2 import ${plates} ${XMCF}/invalid/adhesive_face_invalid_base.xml -o ${OUT}/invalid.k)
expect_match("${output}" "adhesive_face_invalid_base.xml:[0-9]+: error: adhesive_face:" "an invalid xMCF file")
if(EXISTS ${OUT}/invalid.k OR EXISTS ${OUT}/invalid.connections.csv OR EXISTS ${OUT}/invalid.joints.tmp)
  message(FATAL_ERROR "an invalid connection file left files behind")
endif()

file(COPY ${GOLDEN}/lap_plates/lap_plates.k ${GOLDEN}/lap_plates/lap_plates.csv DESTINATION ${OUT})
run_jointgen(0 import ${OUT}/lap_plates.k ${OUT}/lap_plates.csv --folder ${GOLDEN}/database --resolution coarse -o ${OUT}/lap.k)
run_jointgen(0 remove ${OUT}/lap.k --id 2)
file(READ ${OUT}/lap.k master)
file(READ ${OUT}/lap.connections.csv report)
if(master MATCHES "joint_2.k" OR report MATCHES "\n2,screw" OR EXISTS ${OUT}/lap.joints/joint_2.k OR NOT master MATCHES "joint_3.k")
  message(FATAL_ERROR "remove --id 2 left joint 2 behind:\n${master}\n${report}")
endif()
run_jointgen(0 check ${OUT}/lap.k --folder ${GOLDEN}/database)
expect_match("${output}" "2 joints checked, 0 problems" "check after remove")
run_jointgen(2 remove ${OUT}/lap.k --id 2)
# The same with shared meshes: joint 2's mesh file goes with it (no other joint includes it), the
# others' stay; check passes.
run_jointgen(0 import ${OUT}/lap_plates.k ${OUT}/lap_plates.csv --folder ${GOLDEN}/database --resolution coarse --shared-meshes -o ${OUT}/lap_shared.k)
expect_match("${output}" "3 mesh files shared" "import --shared-meshes")
file(READ ${OUT}/lap_shared.joints/joint_2.k joint)
string(REGEX MATCH "\\*INCLUDE_TRANSFORM\n(mesh_[0-9]+.k)" found "${joint}")
set(mesh_2 ${CMAKE_MATCH_1})
if(NOT mesh_2 OR NOT EXISTS ${OUT}/lap_shared.joints/${mesh_2})
  message(FATAL_ERROR "joint 2 written with --shared-meshes includes no mesh file:\n${joint}")
endif()
run_jointgen(0 remove ${OUT}/lap_shared.k --id 2)
file(GLOB meshes_left ${OUT}/lap_shared.joints/mesh_*.k)
list(LENGTH meshes_left meshes_left)
if(EXISTS ${OUT}/lap_shared.joints/${mesh_2} OR NOT meshes_left EQUAL 2)
  message(FATAL_ERROR "remove --id 2 with shared meshes: ${mesh_2} should be gone and two mesh files left (${meshes_left})")
endif()
run_jointgen(0 check ${OUT}/lap_shared.k --folder ${GOLDEN}/database)
expect_match("${output}" "2 joints checked, 0 problems" "check after remove, shared meshes")
file(APPEND ${OUT}/lap.k "$ edited by hand\n")
run_jointgen(1 check ${OUT}/lap.k --folder ${GOLDEN}/database)
expect_match("${output}" "not the master deck its report describes" "check of an edited deck")

# Options that would harm: OUT the deck itself, a point that is not finite, an id out of range
# (exit 2, nothing written); an id asked for later in the file is never given to an earlier
# connection without one.
file(READ ${OUT}/lap_plates.k before)
run_jointgen(2 add-bolt ${OUT}/lap_plates.k --at 22,15,0.5 --type M6 --folder ${GOLDEN}/database -o ${OUT}/lap_plates.k)
file(READ ${OUT}/lap_plates.k after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "add-bolt -o DECK changed the deck")
endif()
# OUT a file the deck includes (the user's mesh), or in the joints folder that OUT's name gives,
# which is written anew: refused, the include as it was.
file(WRITE ${OUT}/lap_main.k "*KEYWORD\n*INCLUDE\nlap_plates.k\n*END\n")
run_jointgen(2 add-bolt ${OUT}/lap_main.k --at 22,15,0.5 --type M6 --folder ${GOLDEN}/database -o ${OUT}/lap_plates.k)
expect_match("${output}" "is a file the deck includes" "add-bolt -o an include")
file(READ ${OUT}/lap_plates.k after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "add-bolt -o INCLUDE changed the include")
endif()
file(MAKE_DIRECTORY ${OUT}/inner.joints)
file(COPY_FILE ${OUT}/lap_plates.k ${OUT}/inner.joints/plates.k)
file(WRITE ${OUT}/inner_main.k "*KEYWORD\n*INCLUDE\ninner.joints/plates.k\n*END\n")
run_jointgen(2 add-bolt ${OUT}/inner_main.k --at 22,15,0.5 --type M6 --folder ${GOLDEN}/database -o ${OUT}/inner.k)
expect_match("${output}" "which is written anew" "add-bolt with an include in OUT's joints folder")
if(NOT EXISTS ${OUT}/inner.joints/plates.k)
  message(FATAL_ERROR "add-bolt removed an include in its joints folder")
endif()
run_jointgen(2 add-bolt ${OUT}/lap_plates.k --at nan,15,0.5 --type M6 --folder ${GOLDEN}/database -o ${OUT}/nan.k)
run_jointgen(2 add-bolt ${OUT}/lap_plates.k --at 22,15,0.5 --type M6 --id -3 --folder ${GOLDEN}/database -o ${OUT}/negative.k)
file(WRITE ${OUT}/ids.csv ",bolt,M6,22,15,0.5\n1,screw,M5,45,15,0.5\n")
run_jointgen(0 import ${OUT}/lap_plates.k ${OUT}/ids.csv --folder ${GOLDEN}/database --resolution coarse -o ${OUT}/ids.k)
file(READ ${OUT}/ids.connections.csv report)
expect_match("${report}" "\n2,bolt,M6,22,15,0.5,1;2,realized,[^\n]*\n1,screw,M5,45,15,0.5,1;2,realized," "ids reserved for later rows")
# A joint where the input deck (jointgen's own master deck) already has one: refused as the
# overlap it is (it passed, and the solver ran two coincident meso domains); beside it, it fits.
run_jointgen(1 add-bolt ${OUT}/ids.k --at 22,15,0.5 --type M6 --folder ${GOLDEN}/database --resolution coarse -o ${OUT}/twice.k)
expect_match("${output}" "overlaps the deck's meso domain 2's" "a bolt where the deck has one")
