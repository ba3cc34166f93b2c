# The numerical stability stress suite (stability.py says what it runs and checks): every example
# at TSSFAC 0.5, 0.7 and 0.9, the crash tube's cases at 1.5 times the study's end time, the single
# joint with its particles moved by 10 % of their spacing and in badly shaped shells. About two
# hours on two cores: label slow. Its table goes to the
# build tree (stability_table.md); docs/stability.md holds the last one recorded.
find_program(DEBIAN_PYTHON3_FOR_STABILITY python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME stability_suite
         COMMAND ${DEBIAN_PYTHON3_FOR_STABILITY} ${CMAKE_CURRENT_SOURCE_DIR}/stability.py --twoscale $<TARGET_FILE:twoscale>
                 --jointgen $<TARGET_FILE:jointgen> --source ${CMAKE_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/runs
                 --table ${CMAKE_CURRENT_BINARY_DIR}/stability_table.md)
set_tests_properties(stability_suite PROPERTIES LABELS slow TIMEOUT 14400)
