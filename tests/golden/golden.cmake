# The golden-deck regression tests, as a cmake -P script. For each CASE (lap_plates, hat_flange):
# the case's shell deck and connection file are what make_decks.py writes; `jointgen import`
# realises the connections (golden database in database/, coarse) into WORK/CASE/expected/; then
#   MODE=check       `deck diff` of the deck written against the checked-in CASE/expected/ (numbers
#                    within 1e-6 mm absolute or 1e-9 relative; every include followed), the
#                    connection reports byte for byte, `jointgen check` on it, and a 0.005 ms
#                    `twoscale run` that must terminate normally;
#   MODE=regenerate  prints what `deck diff` finds against the checked-in decks, then replaces them
#                    (run it through `ninja golden-regenerate` after a deliberate change, and
#                    commit what it wrote).
# Variables: MODE, CASE, JOINTGEN, DECK, TWOSCALE, PYTHON, SOURCE (this folder), WORK.
set(work ${WORK}/${CASE})
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/inputs ${work}/expected)
execute_process(COMMAND ${PYTHON} ${SOURCE}/make_decks.py ${work}/inputs RESULT_VARIABLE rc)
foreach(file ${CASE}.k ${CASE}.csv)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${work}/inputs/${CASE}/${file} ${SOURCE}/${CASE}/${file} RESULT_VARIABLE differ)
  if(NOT rc EQUAL 0 OR (NOT differ EQUAL 0 AND MODE STREQUAL "check"))
    message(FATAL_ERROR "${SOURCE}/${CASE}/${file} is not what make_decks.py writes: run the golden-regenerate target")
  endif()
  file(COPY ${work}/inputs/${CASE}/${file} DESTINATION ${work})
endforeach()
set(joined ${CASE}_joined)
execute_process(COMMAND ${JOINTGEN} import ../${CASE}.k ../${CASE}.csv --resolution coarse --folder ${SOURCE}/database -o ${joined}.k
                WORKING_DIRECTORY ${work}/expected RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "jointgen import ${CASE}: exit ${rc}\n${out}${err}")
endif()
set(checked_in ${SOURCE}/${CASE}/expected)
if(MODE STREQUAL "regenerate")
  if(EXISTS ${checked_in}/${joined}.k)
    execute_process(COMMAND ${DECK} diff ${checked_in}/${joined}.k ${work}/expected/${joined}.k --atol 1e-6 --rtol 1e-9
                    RESULT_VARIABLE differ OUTPUT_VARIABLE changes ERROR_VARIABLE changes)
    if(differ EQUAL 0)
      message(STATUS "${CASE}: no change")
    else()
      message(STATUS "${CASE}: changed\n${changes}")
    endif()
  else()
    message(STATUS "${CASE}: new")
  endif()
  file(REMOVE_RECURSE ${checked_in})
  file(COPY ${work}/expected/ DESTINATION ${checked_in})
  file(COPY ${work}/${CASE}.k ${work}/${CASE}.csv DESTINATION ${SOURCE}/${CASE})
  return()
endif()
execute_process(COMMAND ${DECK} diff ${checked_in}/${joined}.k ${work}/expected/${joined}.k --atol 1e-6 --rtol 1e-9
                RESULT_VARIABLE differ OUTPUT_VARIABLE changes ERROR_VARIABLE changes)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${CASE}: the deck jointgen writes differs from the golden one (if deliberate: ninja golden-regenerate)\n${changes}")
endif()
foreach(report connections.csv connections.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${checked_in}/${joined}.${report} ${work}/expected/${joined}.${report} RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${CASE}: ${joined}.${report} differs from the golden one (if deliberate: ninja golden-regenerate)")
  endif()
endforeach()
execute_process(COMMAND ${JOINTGEN} check ${work}/expected/${joined}.k --folder ${SOURCE}/database RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "jointgen check ${CASE}: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${TWOSCALE} run ${work}/expected/${joined}.k -o ${work}/run --end-time 0.005 --quiet RESULT_VARIABLE rc)
file(READ ${work}/run/messages.log log)
if(NOT rc EQUAL 0 OR NOT log MATCHES "normal termination")
  message(FATAL_ERROR "twoscale run of ${CASE}: exit ${rc}\n${log}")
endif()
