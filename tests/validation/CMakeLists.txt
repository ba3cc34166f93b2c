# Validation: whole runs against theory and experiment (crush of a square tube). Minutes each, so
# label `slow`: run before resolving an issue, not on every push.
add_executable(crush_validation_tests test_square_tube_crush.cpp)
target_link_libraries(crush_validation_tests PRIVATE solver GTest::gtest_main)
target_compile_definitions(crush_validation_tests PRIVATE
                           SQUARE_TUBE_DECK="${CMAKE_SOURCE_DIR}/examples/square_tube/tube.k"
                           RESULTS_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# One process for the whole suite: its tests share one run of the example.
add_test(NAME crush_validation COMMAND crush_validation_tests)
set_tests_properties(crush_validation PROPERTIES LABELS slow TIMEOUT 1800)
