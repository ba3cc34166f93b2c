# jointgen's geometry: flange search on hand-made sheets.
add_executable(jointgen_unit_tests test_flange_search.cpp)
target_link_libraries(jointgen_unit_tests PRIVATE jointgen_geometry GTest::gtest_main)
gtest_discover_tests(jointgen_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast)
