# Runs DECK with TWOSCALE in one process and under MPIEXEC with two ranks (the meso domains shared
# out between them) and requires the same glstat.csv and bndout.csv, byte for byte: the exchange
# is the same in both, so the numbers are. PYTHON first checks that the committed decks are what
# make_four_joints.py writes.
include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/GeneratedIsCurrent.cmake)
file(MAKE_DIRECTORY ${OUT})
require_generated(${PYTHON} ${DECKS}/make_four_joints.py "" ${OUT}/four_joints.k ${DECKS}/four_joints.k)
require_generated(${PYTHON} ${DECKS}/make_four_joints.py --fail ${OUT}/four_joints_failing.k ${DECKS}/four_joints_failing.k)
execute_process(COMMAND ${TWOSCALE} run ${DECKS}/four_joints.k -o ${OUT}/one --quiet RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "one process: exit code ${rc}")
endif()
execute_process(COMMAND ${MPIEXEC} --oversubscribe -np 2 ${TWOSCALE} run ${DECKS}/four_joints.k -o ${OUT}/two --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "two ranks: exit code ${rc}\n${out}${err}")
endif()
file(READ ${OUT}/two/messages.log log)
if(NOT log MATCHES "meso domain 1 \\(rank 1\\)")
  message(FATAL_ERROR "meso domain 1 did not run on rank 1:\n${log}")
endif()
foreach(file glstat.csv bndout.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/one/${file} ${OUT}/two/${file} RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${file} differs between one process and two ranks")
  endif()
endforeach()
