# jointgen add-bolt on the lap joint: PYTHON's make_lap_joint.py writes the committed deck;
# JOINTGEN adds an M6 bolt where the sheets overlap and the written deck runs in TWOSCALE for
# 0.03 ms: normal termination, one meso domain with two couplings, and in jntforc.csv the joint
# force the held sheet puts on the bolt, against the pull (fx < 0) and within 30 % of what that
# sheet's held edge carries (the sheet's own inertia is the difference; 16 % measured at 0.03
# ms, the load still ringing); a bolt where one sheet only lies is refused (exit 2) with the reason.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/GeneratedIsCurrent.cmake)
file(MAKE_DIRECTORY ${OUT})
require_generated(${PYTHON} ${DECKS}/make_lap_joint.py "" ${OUT}/lap_joint.k ${DECKS}/lap_joint.k)
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 30,12,0.5 --type M6 --resolution coarse -o ${OUT}/bolted.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "bolt-M6 1: sheets of parts 1 and 2")
  message(FATAL_ERROR "jointgen add-bolt: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${TWOSCALE} run ${OUT}/bolted.k -o ${OUT}/run --end-time 0.03 --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale run of the bolted deck: exit ${rc} (see ${OUT}/run/messages.log)")
endif()
file(READ ${OUT}/run/messages.log log)
if(NOT log MATCHES "coupling 101: meso domain 1, [0-9]+ points" OR NOT log MATCHES "coupling 102: meso domain 1" OR NOT log MATCHES "normal termination")
  message(FATAL_ERROR "the bolted deck's run lacks its couplings:\n${log}")
endif()
file(STRINGS ${OUT}/run/jntforc.csv joint)
file(STRINGS ${OUT}/run/bndout.csv reactions REGEX ",spc,")
list(GET joint 0 header)
list(GET joint -1 last_joint)
list(GET reactions -1 last_spc)
string(REPLACE "," ";" last_joint "${last_joint}")
string(REPLACE "," ";" last_spc "${last_spc}")
list(GET last_joint 2 joint_fx)
list(GET last_spc 3 spc_fx)
if(NOT header STREQUAL "time,joint,fx,fy,fz,mx,my,mz,broken_bonds" OR NOT joint_fx LESS 0)
  message(FATAL_ERROR "jntforc.csv: header '${header}', last fx ${joint_fx} (expected < 0)")
endif()
execute_process(COMMAND ${PYTHON} -c "import sys; j, s = ${joint_fx}, ${spc_fx}; sys.exit(0 if abs(j - s) <= 0.3 * abs(s) else 1)"
                RESULT_VARIABLE near)
if(NOT near EQUAL 0)
  message(FATAL_ERROR "joint force ${joint_fx} N against the held edge's ${spc_fx} N: more than 30 % apart")
endif()
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 5,12,0.5 --type M6 -o ${OUT}/refused.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "found 1 shell layer" OR EXISTS ${OUT}/refused.k)
  message(FATAL_ERROR "a bolt through one sheet: exit ${rc} (expected 2 and no file)\n${out}${err}")
endif()
