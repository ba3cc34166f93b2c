# Examples are runnable documentation: each one is also a test.
add_test(NAME example_keyword_tour_check
         COMMAND deck check ${CMAKE_CURRENT_SOURCE_DIR}/keyword_tour/tube.k)
add_test(NAME example_keyword_tour_flatten_equal
         COMMAND ${CMAKE_COMMAND} -DDECK=$<TARGET_FILE:deck> -DIN=${CMAKE_CURRENT_SOURCE_DIR}/keyword_tour/tube.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tube_flat.k -P ${CMAKE_CURRENT_SOURCE_DIR}/flatten_and_diff.cmake)
set_tests_properties(example_keyword_tour_check example_keyword_tour_flatten_equal PROPERTIES LABELS fast)

# The square tube: the first 0.3 ms on every push (model checks, contact set-up, output files);
# the whole 60 mm crush is the slow validation test tests/validation/test_square_tube_crush.cpp.
add_test(NAME example_square_tube_start
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:twoscale>|run|${CMAKE_CURRENT_SOURCE_DIR}/square_tube/tube.k|-o|${CMAKE_CURRENT_BINARY_DIR}/square_tube|--end-time|0.3|--quiet"
                 -DEXPECT=0 -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
set_tests_properties(example_square_tube_start PROPERTIES LABELS fast)
# The committed mesh is what make_tube.py writes (where Python is installed).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME example_square_tube_mesh_current
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/square_tube
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/square_tube_mesh -P ${CMAKE_CURRENT_SOURCE_DIR}/mesh_is_current.cmake)
  set_tests_properties(example_square_tube_mesh_current PROPERTIES LABELS fast)
endif()

# The tension coupon (MC-SPG centre, hexahedra outside): the first 0.02 ms on every push (SPG
# keywords, particles and hexahedra on shared nodes) and its particle output read back.
add_test(NAME example_tension_coupon_particles
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DDECK=${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/single_scale.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tension_coupon -DEND_TIME=0.02
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/check_particles.cmake)
set_tests_properties(example_tension_coupon_particles PROPERTIES LABELS fast)
# Its picture: render_coupon.py on that output writes a PNG. The Debian Python that scripts/setup
# gives python3-h5py and python3-matplotlib, not whatever python3 comes first on the PATH.
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME example_tension_coupon_render
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/render_coupon.py
                 -DRESULTS=${CMAKE_CURRENT_BINARY_DIR}/tension_coupon -DPNG=${CMAKE_CURRENT_BINARY_DIR}/tension_coupon/coupon.png
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/check_render.cmake)
set_tests_properties(example_tension_coupon_particles PROPERTIES FIXTURES_SETUP coupon_results)
set_tests_properties(example_tension_coupon_render PROPERTIES LABELS fast FIXTURES_REQUIRED coupon_results)
# The same coupon with its particles moved by up to 10 % of the spacing, run to separation
# (about a minute on two cores, slow label).
add_test(NAME example_tension_coupon_perturbed
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DTWOSCALE=$<TARGET_FILE:twoscale>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tension_coupon_perturbed
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/check_perturbed.cmake)
set_tests_properties(example_tension_coupon_perturbed PROPERTIES LABELS slow)

# The two-scale coupon (shells outside, the centre a meso domain): its start on every push, and
# the comparison with the single-scale coupon run to separation (both decks, slow label).
add_test(NAME example_tension_coupon_two_scale_start
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DTWOSCALE=$<TARGET_FILE:twoscale>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tension_coupon_two_scale
                 -DEND_TIME=0.02 -P ${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/check_two_scale_start.cmake)
set_tests_properties(example_tension_coupon_two_scale_start PROPERTIES LABELS fast)
# The force curves agree within 2 % of the peak force up to the first broken bond (0.9 % measured;
# outside the meso zone the two models differ only in shells against hexahedra for one uniaxial
# stress), the first bonds break within 5 % of one time and both bars separate in the SPG zone.
add_test(NAME example_tension_coupon_compare
         COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tension_coupon/compare_coupon.py --run --check 2
                 --twoscale $<TARGET_FILE:twoscale> --single ${CMAKE_CURRENT_BINARY_DIR}/coupon_single
                 --two ${CMAKE_CURRENT_BINARY_DIR}/coupon_two -o ${CMAKE_CURRENT_BINARY_DIR}/coupon_force.png)
set_tests_properties(example_tension_coupon_compare PROPERTIES LABELS slow)

# The paper's single joint (examples/single_joint), a pair of tests per script of that folder:
# NAME_start (fast) runs the first 0.01 ms on every push, NAME_run (slow) the whole 0.2 ms and
# its checks. The outputs go to the build folder under NAME without "example_".
function(add_single_joint_tests name script)
  string(REPLACE "example_" "" folder ${name})
  foreach(kind start run)
    set(end_time 0.01)
    if(kind STREQUAL "run")
      set(end_time "")
    endif()
    add_test(NAME ${name}_${kind}
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DJOINTGEN=$<TARGET_FILE:jointgen> -DTWOSCALE=$<TARGET_FILE:twoscale>
                     -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/single_joint -DOUT=${CMAKE_CURRENT_BINARY_DIR}/${folder}_${kind}
                     -DEND_TIME=${end_time} -P ${CMAKE_CURRENT_SOURCE_DIR}/single_joint/${script})
  endforeach()
  set_tests_properties(${name}_start PROPERTIES LABELS fast)
  set_tests_properties(${name}_run PROPERTIES LABELS slow)
endfunction()
# The bolt made by jointgen; the run to pull-out checked and drawn (about 2 minutes).
add_single_joint_tests(example_single_joint run_single_joint.cmake)
# Against its single-scale reference (make_single_scale.py: both sheets hexahedra and MC-SPG,
# no shells): both models; the run compares peak and failure displacement, within 5 % (about 4 minutes).
add_single_joint_tests(example_single_joint_single_scale run_single_scale.cmake)

# The crash tube (examples/crash_tube): its mesh is what make_tube.py writes, jointgen realises
# all ten joints, and the joined deck starts (0.002 ms).
add_test(NAME example_crash_tube_start
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DJOINTGEN=$<TARGET_FILE:jointgen> -DTWOSCALE=$<TARGET_FILE:twoscale>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/crash_tube -DOUT=${CMAKE_CURRENT_BINARY_DIR}/crash_tube_start
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_tube/check_start.cmake)
set_tests_properties(example_crash_tube_start PROPERTIES LABELS fast)

# The demo's study (scripts/demo): cases I and II as cases.toml has them (0.3 ms, coarse), checked for the
# paper's findings (check_study.py). About 12 minutes on two cores: label slow.
add_test(NAME example_crash_tube_study
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DTWOSCALE=$<TARGET_FILE:twoscale>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/crash_tube -DOUT=${CMAKE_CURRENT_BINARY_DIR}/crash_tube_study
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/crash_tube/run_study.cmake)
set_tests_properties(example_crash_tube_study PROPERTIES LABELS slow TIMEOUT 3600)

# The coupon tests connection engineers run (examples/joint_coupons): lap shear, cross tension
# and coach peel decks current, each family's joint made on each, one joint per coupon started;
# the nine that run to failure within about 80 minutes on two cores (all but the weld's peel,
# the longest run: README) checked for their textbook failure modes, the 3 mm weld's lap shear
# (interfacial) among them (slow).
add_test(NAME example_joint_coupons_start
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${DEBIAN_PYTHON3} -DJOINTGEN=$<TARGET_FILE:jointgen> -DTWOSCALE=$<TARGET_FILE:twoscale>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/joint_coupons -DOUT=${CMAKE_CURRENT_BINARY_DIR}/joint_coupons_start
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/joint_coupons/check_start.cmake)
set_tests_properties(example_joint_coupons_start PROPERTIES LABELS fast)
add_test(NAME example_joint_coupons_run
         COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/joint_coupons/run_coupons.py --jointgen $<TARGET_FILE:jointgen>
                 --twoscale $<TARGET_FILE:twoscale> --jobs 2 --check -o ${CMAKE_CURRENT_BINARY_DIR}/joint_coupons
                 --only bolt_lap_shear screw_lap_shear weld_lap_shear weld-3_lap_shear bolt_cross_tension screw_cross_tension
                        weld_cross_tension bolt_coach_peel screw_coach_peel)
set_tests_properties(example_joint_coupons_run PROPERTIES LABELS slow TIMEOUT 7200)
