# jointgen add-bolt, add-weld and add-screw on the lap joint: PYTHON's make_lap_joint.py writes
# the committed deck; JOINTGEN adds an M6 bolt (then, apart, a 6 mm spot weld and an M6 screw)
# where the sheets overlap. The bolted and the welded decks run in TWOSCALE for 0.03 ms: normal
# termination, one meso domain with two couplings, and in jntforc.csv the joint force the held
# sheet puts on the joint. The weld's is against the pull (fx < 0) and within 30 % of what that
# sheet's held edge carries (the sheet's own inertia is the difference; 1 % measured). The bolt
# sits in a 6.6 mm hole on its 6.0 mm shank: by 0.03 ms the pulled edge has moved 0.3 mm, less
# than the sheets must slide before the shank bears on both holes, so the bolt carries nothing
# yet; the joint force is the sheets' friction on each other only (24 N measured, where the weld
# carries 5.5 kN then; the bolt itself 0.04 N): below 100 N. `jointgen check` passes on each deck written;
# the bolt written with a shared mesh runs as the bolt written in full (below). A bolt
# where one sheet only lies is not realized (exit 1): the deck is written without it and the
# report says why.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/GeneratedIsCurrent.cmake)
# Field `column` (0-based) of the last line of CSV file `csv` that matches `regex`, into `out`.
function(last_field csv regex column out)
  file(STRINGS ${csv} lines REGEX "${regex}")
  list(GET lines -1 last)
  string(REPLACE "," ";" last "${last}")
  list(GET last ${column} value)
  set(${out} ${value} PARENT_SCOPE)
endfunction()
file(MAKE_DIRECTORY ${OUT})
require_generated(${PYTHON} ${DECKS}/make_lap_joint.py "" ${OUT}/lap_joint.k ${DECKS}/lap_joint.k)
foreach(joint "bolt;M6;bolted" "weld;6;welded" "screw;M6;screwed")
  list(GET joint 0 family)
  list(GET joint 1 size)
  list(GET joint 2 name)
  execute_process(COMMAND ${JOINTGEN} add-${family} ${DECKS}/lap_joint.k --at 30,12,0.5 --type ${size} --resolution coarse -o ${OUT}/${name}.k
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "${family} ${size} 1: sheets of parts 1 and 2")
    message(FATAL_ERROR "jointgen add-${family}: exit ${rc}\n${out}${err}")
  endif()
  execute_process(COMMAND ${JOINTGEN} check ${OUT}/${name}.k RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "1 joints checked, 0 problems")
    message(FATAL_ERROR "jointgen check ${name}.k: exit ${rc}\n${out}${err}")
  endif()
  if(name STREQUAL "screwed")
    break()  # realised and checked; its run is as long as the two others together
  endif()
  execute_process(COMMAND ${TWOSCALE} run ${OUT}/${name}.k -o ${OUT}/run_${name} --end-time 0.03 --quiet RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "twoscale run of the ${name} deck: exit ${rc} (see ${OUT}/run_${name}/messages.log)")
  endif()
  file(READ ${OUT}/run_${name}/messages.log log)
  if(NOT log MATCHES "coupling 101: meso domain 1, [0-9]+ points" OR NOT log MATCHES "coupling 102: meso domain 1" OR NOT log MATCHES "normal termination")
    message(FATAL_ERROR "the ${name} deck's run lacks its couplings:\n${log}")
  endif()
  file(STRINGS ${OUT}/run_${name}/jntforc.csv forces)
  list(GET forces 0 header)
  last_field(${OUT}/run_${name}/jntforc.csv "." 2 joint_fx)
  last_field(${OUT}/run_${name}/bndout.csv ",spc," 3 spc_fx)
  if(NOT header STREQUAL "time,joint,fx,fy,fz,mx,my,mz,broken_bonds")
    message(FATAL_ERROR "${name}: jntforc.csv: header '${header}'")
  endif()
  if(name STREQUAL "bolted")
    execute_process(COMMAND ${PYTHON} -c "import sys; sys.exit(0 if abs(${joint_fx}) < 100.0 else 1)" RESULT_VARIABLE free)
    if(NOT free EQUAL 0)
      message(FATAL_ERROR "bolted: the joint carries ${joint_fx} N before the bolt's clearance has closed (expected below 100 N: friction only)")
    endif()
    continue()
  endif()
  if(NOT joint_fx LESS 0)
    message(FATAL_ERROR "${name}: last fx ${joint_fx} (expected < 0)")
  endif()
  execute_process(COMMAND ${PYTHON} -c "import sys; j, s = ${joint_fx}, ${spc_fx}; sys.exit(0 if abs(j - s) <= 0.3 * abs(s) else 1)"
                  RESULT_VARIABLE near)
  if(NOT near EQUAL 0)
    message(FATAL_ERROR "${name}: joint force ${joint_fx} N against the held edge's ${spc_fx} N: more than 30 % apart")
  endif()
endforeach()
# The bolted deck again with --shared-meshes (its meshes in bolted_shared.joints/mesh_1.k, read
# through *INCLUDE_TRANSFORM): the same run. Its nodes differ from the bolted deck's by the
# rounding of their columns (1e-7 mm in 0.5 mm particles, 2e-7 of the spacing); 0.03 ms of
# loading with no bond broken and the clearance still open has nothing that would amplify that a
# hundredfold, so the joint forces agree within 1e-4 (3e-7 measured).
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 30,12,0.5 --type M6 --resolution coarse --shared-meshes -o ${OUT}/bolted_shared.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "1 mesh files shared" OR NOT EXISTS ${OUT}/bolted_shared.joints/mesh_1.k)
  message(FATAL_ERROR "jointgen add-bolt --shared-meshes: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${TWOSCALE} run ${OUT}/bolted_shared.k -o ${OUT}/run_bolted_shared --end-time 0.03 --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale run of the bolted deck with a shared mesh: exit ${rc}")
endif()
last_field(${OUT}/run_bolted/jntforc.csv "." 2 full_fx)
last_field(${OUT}/run_bolted_shared/jntforc.csv "." 2 shared_fx)
execute_process(COMMAND ${PYTHON} -c "import sys; a, b = ${full_fx}, ${shared_fx}; sys.exit(0 if abs(a - b) <= 1e-4 * abs(a) else 1)"
                RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the bolt with a shared mesh carries ${shared_fx} N, written in full ${full_fx} N: more than 1e-4 apart")
endif()
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 5,12,0.5 --type M6 -o ${OUT}/refused.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${OUT}/refused.connections.csv report)
if(NOT rc EQUAL 1 OR NOT err MATCHES "found 1 shell layer" OR NOT report MATCHES "1,bolt,M6,5,12,0.5,1,failed,\"found 1 shell layer"
   OR EXISTS ${OUT}/refused.joints/joint_1.k)
  message(FATAL_ERROR "a bolt through one sheet: exit ${rc} (expected 1, no joint file, and the report's reason)\n${out}${err}\n${report}")
endif()
