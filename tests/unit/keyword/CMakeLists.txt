# Unit tests of the keyword library: numbers, card parsing, parameters, reader format rules and
# the writer. Fast (no files outside the system temp folder), so they run on every push and under
# the sanitizers.
add_executable(keyword_unit_tests
  test_fortran_number.cpp
  test_card_parser.cpp
  test_parameters.cpp
  test_reader.cpp
  test_writer.cpp
  test_edge_cases.cpp
  test_deck_files.cpp
  test_include_transform.cpp
)
target_link_libraries(keyword_unit_tests PRIVATE keyword GTest::gtest_main)
gtest_discover_tests(keyword_unit_tests)
# Labels `fast` and `sanitize` for every test of this folder. `gtest_discover_tests(... PROPERTIES
# LABELS "fast;sanitize")` does not work: the discovery script splits the list and the tests end up
# with the label `fast` only and a bogus property `sanitize` (CMake issue 17812). A directory's
# LABELS apply to all tests registered in it, discovered ones included.
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)
