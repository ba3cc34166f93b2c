# `cmake --install` into WORK/installed, then the prefix moved to WORK/moved: what the installed
# tools read at run time (the joint database, report.py) must be found relative to them, not
# through a path compiled in. cmake -P with BUILD (the build tree), WORK (emptied first), LAP_JOINT
# (tests/verification/decks/lap_joint.k) and GOLDEN (tests/golden). Checks, with the moved tools:
#   bin/ holds deck, jointgen and twoscale only (no test programs or benchmarks);
#   `jointgen database list` lists bolts, screws and welds; `jointgen add-bolt` realises an M6
#   bolt in the lap joint and `deck check` accepts the deck written;
#   `twoscale batch` runs a one-case study (the golden lap plates, their bolt only) through the
#   installed jointgen and database and draws its plots with the installed report.py;
#   TWOSCALE_JOINT_DATABASE overrides: a folder with bolt.toml alone lists bolts only, an empty
#   folder is an error naming the variable and the folder (exit 2);
#   without the installed data, `jointgen database list` and `twoscale report` fail (exit 2)
#   naming the installed place and the variable: the source tree is not read.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/CliChecks.cmake)
unset(ENV{TWOSCALE_JOINT_DATABASE})
unset(ENV{TWOSCALE_REPORT_SCRIPT})
file(REMOVE_RECURSE ${WORK})
run_checked(0 ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/installed)
file(RENAME ${WORK}/installed ${WORK}/moved)
set(bin ${WORK}/moved/bin)
set(data ${WORK}/moved/share/twoscale)

file(GLOB programs RELATIVE ${bin} ${bin}/*)
list(SORT programs)
if(NOT programs STREQUAL "deck;jointgen;twoscale")
  message(FATAL_ERROR "bin/ holds '${programs}', expected deck;jointgen;twoscale")
endif()

run_checked(0 ${bin}/jointgen database list)
foreach(entry bolt-M6 screw-M5 weld-6)
  expect_match("${output}" "(^|\n)${entry} " "jointgen database list")
endforeach()

run_checked(0 ${bin}/jointgen add-bolt ${LAP_JOINT} --at 30,12,0.5 --type M6 --resolution coarse -o ${WORK}/bolted.k)
expect_match("${output}" "bolt M6 1: sheets of parts 1 and 2" "jointgen add-bolt")
run_checked(0 ${bin}/deck check ${WORK}/bolted.k)

file(MAKE_DIRECTORY ${WORK}/study)
file(COPY ${GOLDEN}/lap_plates/lap_plates.k DESTINATION ${WORK}/study)
file(WRITE ${WORK}/study/lap_plates.csv "id,type,size,x,y,z,parts\n1,bolt,M6,22,15,0.5,1;2\n")  # the bolt alone: a few seconds
file(WRITE ${WORK}/study/cases.toml "schema = 1
deck = \"lap_plates.k\"
connections = \"lap_plates.csv\"
resolution = \"coarse\"
end_time = 0.002
crush_set = 2
crush_direction = \"x\"
speed = 10.0
[[case]]
name = \"base\"
")
run_checked(0 ${bin}/twoscale batch ${WORK}/study/cases.toml -o ${WORK}/study/out)
expect_match("${output}" "base: finished" "twoscale batch")
if(NOT EXISTS ${WORK}/study/out/crush_force.png)
  message(FATAL_ERROR "twoscale batch drew no crush_force.png (report.log: ${WORK}/study/out/report.log)\n${output}")
endif()

file(MAKE_DIRECTORY ${WORK}/bolts_only ${WORK}/empty)
file(COPY ${data}/joint_database/bolt.toml DESTINATION ${WORK}/bolts_only)
run_checked(0 ${CMAKE_COMMAND} -E env TWOSCALE_JOINT_DATABASE=${WORK}/bolts_only ${bin}/jointgen database list)
expect_match("${output}" "(^|\n)bolt-M6 " "jointgen database list of bolt.toml alone")
expect_no_match("${output}" "(^|\n)(screw|weld)-" "jointgen database list of bolt.toml alone")
run_checked(2 ${CMAKE_COMMAND} -E env TWOSCALE_JOINT_DATABASE=${WORK}/empty ${bin}/jointgen database list)
expect_contains("${output}" "the joint database (a folder of *.toml files) not found; looked in:\n  ${WORK}/empty (TWOSCALE_JOINT_DATABASE)"
             "jointgen database list of an empty folder")

file(REMOVE_RECURSE ${data}/joint_database)
file(REMOVE ${data}/report.py)
run_checked(2 ${bin}/jointgen database list)
expect_contains("${output}" "looked in:\n  ${data}/joint_database (installed, beside ${bin})\nset TWOSCALE_JOINT_DATABASE to"
             "jointgen database list without the installed database")
run_checked(2 ${bin}/twoscale report ${WORK}/study/out)
expect_contains("${output}" "looked in:\n  ${data}/report.py (installed, beside ${bin})\nset TWOSCALE_REPORT_SCRIPT to"
             "twoscale report without the installed report.py")
