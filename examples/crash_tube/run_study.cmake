# The crash-tube study as the demo runs it (cmake -P; PYTHON, TWOSCALE, SOURCE (this folder), OUT):
# both cases through `twoscale batch` at coarse resolution, two jobs, then
# check_study.py checks the paper's findings and the report, and render_tube.py draws the tubes.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${TWOSCALE} batch ${SOURCE}/cases.toml -o ${OUT} --jobs 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "twoscale batch of the crash tube: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/check_study.py ${OUT} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the crash-tube study does not show the paper's findings")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/render_tube.py ${OUT} -o ${OUT}/crash_tube.png RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(SIZE ${OUT}/crash_tube.png size)
if(NOT rc EQUAL 0 OR size LESS 20000)
  message(FATAL_ERROR "render_tube.py: exit ${rc}\n${out}${err}")
endif()
