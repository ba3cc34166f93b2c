# Verification: physics with known answers, run through the whole model path (deck text, model
# builder, shell domain). Each test states its expected number and why its tolerance holds.
# One GoogleTest executable of verification tests on the solver (label sanitize: the sanitizer
# build runs them too).
function(verification_tests name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE solver GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS sanitize)
endfunction()

verification_tests(shell_verification_tests test_shell_verification.cpp)
target_compile_definitions(shell_verification_tests PRIVATE
                           KEYWORD_TOUR_DECK="${CMAKE_SOURCE_DIR}/examples/keyword_tour/tube.k")
set_property(DIRECTORY APPEND PROPERTY LABELS fast)

# twoscale run: exit codes (0 normal, 2 input error with file:line, 3 numerical failure) and the
# results it leaves.
set(decks ${CMAKE_CURRENT_SOURCE_DIR}/decks)
function(twoscale_cli_test name expect deck)
  cmake_parse_arguments(arg "" "OUTPUT_HAS" "ARGS" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  string(JOIN "|" extra "" ${arg_ARGS})
  add_test(NAME twoscale_cli_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:twoscale>|run|${deck}|-o|${out}|--quiet${extra}" -DEXPECT=${expect}
                   "-DOUTPUT_HAS=${arg_OUTPUT_HAS}" -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
  set_tests_properties(twoscale_cli_${name} PROPERTIES LABELS fast)
endfunction()
twoscale_cli_test(normal 0 ${decks}/single_shell_tension.k)
twoscale_cli_test(missing_section 2 ${decks}/missing_section.k
                  OUTPUT_HAS "missing_section.k:25:1: error: *PART secid: section 7 does not exist")
twoscale_cli_test(unsupported_contact_type 2 ${decks}/unsupported_contact_type.k
                  OUTPUT_HAS "error: *CONTACT_AUTOMATIC_NODES_TO_SURFACE: not supported by the solver")
# A plate included twice, once through *INCLUDE_TRANSFORM (offsets and a translation), runs; a
# TRANID without its *DEFINE_TRANSFORMATION is an input error at its field.
twoscale_cli_test(include_transform 0 ${decks}/transformed_plates.k)
twoscale_cli_test(include_transform_bad_tranid 2 ${decks}/bad_tranid.k
                  OUTPUT_HAS "bad_tranid.k:13:0: error: *INCLUDE_TRANSFORM tranid: no *DEFINE_TRANSFORMATION with TRANID 4 in the deck")
twoscale_cli_test(unstable_time_step 3 ${decks}/unstable_time_step.k OUTPUT_HAS "numerical failure: energy balance broken")
# An edge driven at 1e7 mm/ms: the element is stretched a thousand times its size in a step, the
# energies go negative; that ran to "normal termination" (exit 0).
twoscale_cli_test(driven_too_fast 3 ${decks}/driven_too_fast.k OUTPUT_HAS "below zero at cycle")
# --version, and the same line at the top of messages.log.
add_test(NAME twoscale_cli_version
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:twoscale>|--version" -DEXPECT=0
                 "-DOUTPUT_HAS=twoscale ${PROJECT_VERSION} (commit " -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
set_tests_properties(twoscale_cli_version PROPERTIES LABELS fast)
add_test(NAME twoscale_messages_name_the_version
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DDECK=${decks}/single_shell_tension.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/messages_version -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_messages_version.cmake)
set_tests_properties(twoscale_messages_name_the_version PROPERTIES LABELS fast)
add_test(NAME twoscale_interrupted_by_signals
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DDECK=${decks}/at_rest.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/interrupted -P ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.cmake)
set_tests_properties(twoscale_interrupted_by_signals PROPERTIES LABELS fast)
add_test(NAME twoscale_results_folder_is_the_runs
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DDECK=${decks}/single_shell_tension.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/results_folder/run -P ${CMAKE_CURRENT_SOURCE_DIR}/check_results_folder.cmake)
set_tests_properties(twoscale_results_folder_is_the_runs PROPERTIES LABELS fast)
# A deck cut off inside *NODE (nodes, no elements) crashed the run's summary: now an input error.
twoscale_cli_test(nodes_without_elements 2 ${decks}/nodes_without_elements.k
                  OUTPUT_HAS "nodes_without_elements.k:1:1: error: *ELEMENT_SHELL: the deck has no elements")
# Options that are not numbers in their range: "nan" passed CLI11's own checks and ran.
twoscale_cli_test(end_time_nan 2 ${decks}/single_shell_tension.k ARGS --end-time nan
                  OUTPUT_HAS "--end-time: must be a positive time (ms), not nan")
twoscale_cli_test(tssfac_nan 2 ${decks}/single_shell_tension.k ARGS --tssfac nan
                  OUTPUT_HAS "--tssfac: must be a number from 0.001 to 1, not nan")
twoscale_cli_test(threads_zero 2 ${decks}/single_shell_tension.k ARGS --threads 0
                  OUTPUT_HAS "--threads: must be a number from 1 to 1024, not 0")
twoscale_cli_test(coupling_without_host 2 ${decks}/coupling_without_host.k
                  OUTPUT_HAS "coupling_without_host.k:48: *TWOSCALE_COUPLING_SHELL nsid: coupling 1: 4 coupling points find no host shell within half its thickness plus the tolerance: nodes 101, 102, 103, 104 (nothing was run)")

# Field output read back by h5dump. One element pulled to a log strain of ln(10.2/10): plastic
# incompressibility and the elastic Poisson contraction give a thickness strain of
# -(eps - sigma/E)/2 - nu sigma/E = -0.00967, so t = exp(-0.009675) = 0.99037; the thickness is
# updated linearly each step, which the 1e-5 tolerance covers (1000 steps of 1e-5 strain).
add_test(NAME twoscale_field_output_thickness
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DDECK=${decks}/single_shell_tension.k
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/field_output -DFRAMES=11 -DTHICKNESS=0.990372 -DTOLERANCE_MICRO=10
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_fields.cmake)
set_tests_properties(twoscale_field_output_thickness PROPERTIES LABELS fast)

verification_tests(solid_verification_tests test_solid_verification.cpp)
verification_tests(taylor_bar_verification_tests test_taylor_bar.cpp)

verification_tests(spg_verification_tests test_spg_verification.cpp)
verification_tests(spg_mode_verification_tests test_spg_modes.cpp)
verification_tests(spg_step_verification_tests test_spg_stable_step.cpp)

verification_tests(coupling_verification_tests test_coupling_verification.cpp)

# MPI co-simulation: two ranks give the numbers of one process; a meso domain that fails on rank
# 1 stops the whole job with its message and exit code 3 (the timeout would catch a hang). Open
# MPI refuses root without its two allow-run-as-root variables: set here, never in the solver;
# --oversubscribe lets two ranks start on a machine with one core.
set(mpi_environment "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1")
find_program(DEBIAN_PYTHON3_FOR_DECKS python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME twoscale_mpi_same_result
         COMMAND ${CMAKE_COMMAND} -DTWOSCALE=$<TARGET_FILE:twoscale> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DPYTHON=${DEBIAN_PYTHON3_FOR_DECKS}
                 -DDECKS=${decks} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_same_result.cmake)
add_test(NAME twoscale_mpi_failing_rank
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${MPIEXEC_EXECUTABLE}|--oversubscribe|-np|2|$<TARGET_FILE:twoscale>|run|${decks}/four_joints_failing.k|-o|${CMAKE_CURRENT_BINARY_DIR}/mpi_failing|--quiet"
                 -DEXPECT=3 "-DOUTPUT_MATCHES=numerical failure: meso domain 1: solid [0-9]+ \\(part 2\\) inverted"
                 -P ${CMAKE_SOURCE_DIR}/tests/decks/cli_exit_code.cmake)
set_tests_properties(twoscale_mpi_same_result twoscale_mpi_failing_rank PROPERTIES LABELS fast ENVIRONMENT "${mpi_environment}" TIMEOUT 180)

# jointgen add-bolt: a joint realised in a lap joint runs; one where a single sheet lies is refused.
add_test(NAME jointgen_add_bolt_runs
         COMMAND ${CMAKE_COMMAND} -DJOINTGEN=$<TARGET_FILE:jointgen> -DTWOSCALE=$<TARGET_FILE:twoscale> -DPYTHON=${DEBIAN_PYTHON3_FOR_DECKS}
                 -DDECKS=${decks} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/jointgen_add_bolt -P ${CMAKE_CURRENT_SOURCE_DIR}/jointgen_add_bolt.cmake)
set_tests_properties(jointgen_add_bolt_runs PROPERTIES LABELS fast)
# jointgen import (the xMCF suite's files, a CSV), remove and check.
add_test(NAME jointgen_import_remove_check
         COMMAND ${CMAKE_COMMAND} -DJOINTGEN=$<TARGET_FILE:jointgen> -DPYTHON=${DEBIAN_PYTHON3_FOR_DECKS} -DGOLDEN=${CMAKE_SOURCE_DIR}/tests/golden
                 -DXMCF=${CMAKE_SOURCE_DIR}/../shared/connections/xmcf -DOUT=${CMAKE_CURRENT_BINARY_DIR}/jointgen_import
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/jointgen_import.cmake)
set_tests_properties(jointgen_import_remove_check PROPERTIES LABELS fast)
# jointgen stopped by SIGINT, and by its parent (a batch) killed outright: nothing left behind.
add_test(NAME jointgen_interrupted
         COMMAND ${DEBIAN_PYTHON3_FOR_DECKS} ${CMAKE_CURRENT_SOURCE_DIR}/jointgen_interrupt_test.py $<TARGET_FILE:jointgen>
                 ${CMAKE_CURRENT_BINARY_DIR}/jointgen_interrupted)
set_tests_properties(jointgen_interrupted PROPERTIES LABELS fast TIMEOUT 120)

verification_tests(spg_kernel_verification_tests test_spg_kernels.cpp)

verification_tests(fastener_contact_verification_tests test_fastener_contact.cpp)

verification_tests(surface_contact_verification_tests test_surface_contact.cpp)
