# The run-time-against-error study (accuracy.py says what it runs and measures). The study itself
# takes about an hour on two cores: scripts/accuracy runs it; the test here checks its error
# measures on curves with closed-form answers.
find_program(DEBIAN_PYTHON3_FOR_ACCURACY python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME accuracy_measures COMMAND ${DEBIAN_PYTHON3_FOR_ACCURACY} ${CMAKE_CURRENT_SOURCE_DIR}/accuracy.py --self-test)
set_tests_properties(accuracy_measures PROPERTIES LABELS fast)
