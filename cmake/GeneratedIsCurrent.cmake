# For cmake -P test scripts: require_generated(PYTHON SCRIPT ARGS OUT COMMITTED) runs the Python
# SCRIPT with ARGS (a list), writing OUT, and fails unless OUT equals the COMMITTED file: a
# committed deck must be what its generator writes.
function(require_generated python script args out committed)
  execute_process(COMMAND ${python} ${script} ${args} OUTPUT_FILE ${out} RESULT_VARIABLE rc)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${out} ${committed} RESULT_VARIABLE differ)
  if(NOT rc EQUAL 0 OR NOT differ EQUAL 0)
    message(FATAL_ERROR "${committed} is not what ${script} ${args} writes: rerun it")
  endif()
endfunction()
