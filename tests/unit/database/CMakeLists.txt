# The joint database's reader against the shipped data files and against bad ones.
add_executable(database_unit_tests test_joint_database.cpp)
target_link_libraries(database_unit_tests PRIVATE database keyword GTest::gtest_main)
gtest_discover_tests(database_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)
