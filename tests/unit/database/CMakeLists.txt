# The joint database's reader against the shipped data files and against bad ones.
add_executable(database_unit_tests test_joint_database.cpp)
target_link_libraries(database_unit_tests PRIVATE database keyword GTest::gtest_main)
gtest_discover_tests(database_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)

# jointgen database: list and show, and an unknown name (exit 2).
add_test(NAME jointgen_database_show
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|database|show|bolt-M6" -DEXPECT=0
                 "-DOUTPUT_HAS=patch: SPG ring to r = 6.5 mm, solid ring to r = 9.5 mm" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
add_test(NAME jointgen_database_unknown
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|database|show|bolt-M7" -DEXPECT=2
                 "-DOUTPUT_HAS=error: no joint 'bolt-M7'" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
