# The single joint against its single-scale reference (cmake -P; PYTHON, JOINTGEN, TWOSCALE,
# SOURCE (this folder), OUT, END_TIME (empty: the deck's 0.4 ms, then the comparison)):
# jointgen add-bolt realises the coarse bolt, make_single_scale.py turns its deck into one meso
# model (both sheets hexahedra and MC-SPG), twoscale runs both, compare_single_scale.py compares
# the joint forces: peak and failure displacement within 5 %, as the joint-fidelity issue asks.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${JOINTGEN} add-bolt ${SOURCE}/single_joint_shells.k --at 45,15,0.5 --type M6 --resolution coarse -o ${OUT}/single_joint.k
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "jointgen add-bolt: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/make_single_scale.py ${SOURCE}/single_joint_shells.k ${OUT}/single_joint.joints/joint_1.k
                OUTPUT_FILE ${OUT}/single_scale.k RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_single_scale.py: exit ${rc}\n${err}")
endif()
set(end)
if(END_TIME)
  set(end --end-time ${END_TIME})
endif()
foreach(model single_joint single_scale)
  execute_process(COMMAND ${TWOSCALE} run ${OUT}/${model}.k -o ${OUT}/${model} ${end} --quiet RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "twoscale run ${model}.k: exit ${rc} (see ${OUT}/${model}/messages.log)")
  endif()
endforeach()
if(END_TIME)
  return()
endif()
execute_process(COMMAND ${PYTHON} ${SOURCE}/compare_single_scale.py ${OUT}/single_joint ${OUT}/single_scale --tolerance 0.05 -o ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compare_single_scale.py: exit ${rc}")
endif()
