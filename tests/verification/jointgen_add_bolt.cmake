# jointgen add-bolt on the lap joint: PYTHON's make_lap_joint.py writes the committed deck;
# JOINTGEN adds an M6 bolt where the sheets overlap and the written deck runs in TWOSCALE for
# 0.005 ms (normal termination, one meso domain with two couplings); a bolt where one sheet only
# lies is refused (exit 2) with the reason.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/GeneratedIsCurrent.cmake)
file(MAKE_DIRECTORY ${OUT})
require_generated(${PYTHON} ${DECKS}/make_lap_joint.py "" ${OUT}/lap_joint.k ${DECKS}/lap_joint.k)
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 30,12,0.5 --type M6 --resolution coarse -o ${OUT}/bolted.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "bolt-M6 1: sheets of parts 1 and 2")
  message(FATAL_ERROR "jointgen add-bolt: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${TWOSCALE} run ${OUT}/bolted.k -o ${OUT}/run --end-time 0.005 --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale run of the bolted deck: exit ${rc} (see ${OUT}/run/messages.log)")
endif()
file(READ ${OUT}/run/messages.log log)
if(NOT log MATCHES "coupling 101: meso domain 1, [0-9]+ points" OR NOT log MATCHES "coupling 102: meso domain 1" OR NOT log MATCHES "normal termination")
  message(FATAL_ERROR "the bolted deck's run lacks its couplings:\n${log}")
endif()
execute_process(COMMAND ${JOINTGEN} add-bolt ${DECKS}/lap_joint.k --at 5,12,0.5 --type M6 -o ${OUT}/refused.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "found 1 shell layer" OR EXISTS ${OUT}/refused.k)
  message(FATAL_ERROR "a bolt through one sheet: exit ${rc} (expected 2 and no file)\n${out}${err}")
endif()
