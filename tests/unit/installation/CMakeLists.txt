# Where the tools find their run-time files (installation/locate.hpp).
add_executable(installation_unit_tests test_locate.cpp)
target_link_libraries(installation_unit_tests PRIVATE installation keyword GTest::gtest_main)
gtest_discover_tests(installation_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)
