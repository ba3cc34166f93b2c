# The crash tube's start (cmake -P; PYTHON, JOINTGEN, TWOSCALE, SOURCE (this folder), OUT): the
# committed mesh is what make_tube.py writes; jointgen import realises all ten joints of
# joints.csv (exit 0, each between parts 1 and 2); the joined deck runs 0.002 ms to a normal
# termination with ten meso domains.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${PYTHON} ${SOURCE}/make_tube.py WORKING_DIRECTORY ${OUT} RESULT_VARIABLE rc)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/tube_mesh.k ${SOURCE}/tube_mesh.k RESULT_VARIABLE differ)
if(NOT rc EQUAL 0 OR NOT differ EQUAL 0)
  message(FATAL_ERROR "${SOURCE}/tube_mesh.k is not what make_tube.py writes: rerun it")
endif()
execute_process(COMMAND ${JOINTGEN} import ${SOURCE}/tube.k ${SOURCE}/joints.csv --resolution coarse -o ${OUT}/case_I.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(STRINGS ${OUT}/case_I.connections.csv rows REGEX ",realized,")
list(LENGTH rows realized)
if(NOT rc EQUAL 0 OR NOT realized EQUAL 10 OR NOT out MATCHES "bolt M6 10: sheets of parts 1 and 2")
  message(FATAL_ERROR "jointgen import of the crash tube: exit ${rc}, ${realized} realized\n${out}${err}")
endif()
execute_process(COMMAND ${TWOSCALE} run ${OUT}/case_I.k -o ${OUT}/run --end-time 0.002 --quiet RESULT_VARIABLE rc)
file(READ ${OUT}/run/messages.log log)
if(NOT rc EQUAL 0 OR NOT log MATCHES "normal termination" OR NOT log MATCHES "meso domain 10: ")
  message(FATAL_ERROR "twoscale run of the crash tube: exit ${rc}\n${log}")
endif()
