# jointgen's geometry: flange search on hand-made sheets and on a deck's shells; the joint's rings meshed by gmsh.
add_executable(jointgen_unit_tests test_flange_search.cpp test_ring_mesh.cpp)
target_link_libraries(jointgen_unit_tests PRIVATE jointgen_geometry GTest::gtest_main)
target_compile_definitions(jointgen_unit_tests PRIVATE COUPON_DECK="${CMAKE_SOURCE_DIR}/examples/tension_coupon/two_scale.k")
gtest_discover_tests(jointgen_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast)
