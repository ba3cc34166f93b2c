# Unit and element-level verification tests of the solver's kernels (no deck, no time loop).
add_executable(solver_unit_tests test_material.cpp test_shell_bt.cpp test_model_builder.cpp test_rk_shape.cpp test_solid_hex.cpp test_neighbour_search.cpp test_rigid_body.cpp test_spg_kernel.cpp test_spg_mode_control.cpp test_spg_moment_restoration.cpp test_highest_frequency.cpp test_include_transform_model.cpp)
target_link_libraries(solver_unit_tests PRIVATE solver GTest::gtest_main)
gtest_discover_tests(solver_unit_tests)
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)
