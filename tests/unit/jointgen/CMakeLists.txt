# jointgen's geometry: flange search on hand-made sheets and on a deck's shells; the joint's rings meshed by gmsh.
add_executable(jointgen_unit_tests test_flange_search.cpp test_ring_mesh.cpp test_connection_file.cpp test_assembly.cpp
  test_deck_domains.cpp)
target_link_libraries(jointgen_unit_tests PRIVATE jointgen_geometry fmt::fmt GTest::gtest_main)
target_compile_definitions(jointgen_unit_tests PRIVATE COUPON_DECK="${CMAKE_SOURCE_DIR}/examples/tension_coupon/two_scale.k"
                           XMCF_SUITE="${CMAKE_SOURCE_DIR}/../shared/connections/xmcf")
gtest_discover_tests(jointgen_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast)

# jointgen --version: the version and the commit it was built from.
add_test(NAME jointgen_version
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|--version" -DEXPECT=0
                 "-DOUTPUT_HAS=jointgen ${PROJECT_VERSION} (commit " -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
set_tests_properties(jointgen_version PROPERTIES LABELS fast)

# A deck without shells (an empty file) is an input error: exit 2 and nothing written (it was
# exit 1 with a master deck of no joint written).
add_test(NAME jointgen_empty_deck
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|add-bolt|${CMAKE_SOURCE_DIR}/tests/decks/malformed/empty.k|--at|0,0,0|--type|M6|-o|${CMAKE_CURRENT_BINARY_DIR}/empty_joined.k"
                 -DEXPECT=2 -DABSENT=${CMAKE_CURRENT_BINARY_DIR}/empty_joined.k
                 "-DOUTPUT_HAS=error: the deck has no shells (*ELEMENT_SHELL): nothing to join" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
set_tests_properties(jointgen_empty_deck PROPERTIES LABELS fast)

# jointgen database: list and show, and an unknown name (exit 2).
add_test(NAME jointgen_database_show
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|database|show|bolt-M6" -DEXPECT=0
                 "-DOUTPUT_HAS=patch: SPG ring to r = 6.5 mm, solid ring to r = 9.5 mm" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
add_test(NAME jointgen_database_unknown
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|database|show|bolt-M7" -DEXPECT=2
                 "-DOUTPUT_HAS=error: no joint 'bolt-M7'" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
# TWOSCALE_JOINT_DATABASE is the only place looked in when set: an empty folder is an error that
# names it (exit 2), even though the source tree's database is there (it listed nothing, exit 0).
set(empty_database ${CMAKE_CURRENT_BINARY_DIR}/empty_database)
file(MAKE_DIRECTORY ${empty_database})
add_test(NAME jointgen_database_variable_empty
         COMMAND ${CMAKE_COMMAND} -E env TWOSCALE_JOINT_DATABASE=${empty_database}
                 ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:jointgen>|database|list" -DEXPECT=2
                 "-DOUTPUT_HAS=  ${empty_database} (TWOSCALE_JOINT_DATABASE)"
                 -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
