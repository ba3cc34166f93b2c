# batch: `twoscale batch` and `twoscale report` (design studies, batch/README.md). It drives jointgen
# and the solver through their command lines as child processes, so it links neither: keyword
# (to find the base deck's *PARAMETER cards) and the file-format libraries only, never
# jointgen_geometry, CGAL or gmsh.
add_library(batch
  src/study.cpp
  src/study_manifest.cpp
  src/connection_table.cpp
  src/deck_template.cpp
  src/input_hash.cpp
  src/child_process.cpp
  src/case_job.cpp
  src/progress_line.cpp
  src/csv_table.cpp
  src/case_results.cpp
  src/study_report.cpp
  src/batch_runner.cpp
)
target_include_directories(batch PUBLIC include)
target_link_libraries(batch PUBLIC installation PRIVATE process keyword tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
target_compile_features(batch PUBLIC cxx_std_20)
# The plots are drawn by report.py with Debian's python3 (it has matplotlib and numpy; another
# python3 first on PATH may not): the build tree's twoscale runs it where it is in the source
# tree, an installed one the copy installed beside it (TWOSCALE_REPORT_SCRIPT overrides).
find_program(TWOSCALE_REPORT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT TWOSCALE_REPORT_PYTHON)
  set(TWOSCALE_REPORT_PYTHON /usr/bin/python3)
endif()
target_compile_definitions(batch PRIVATE TWOSCALE_REPORT_SCRIPT_BUILD_TREE="${CMAKE_CURRENT_SOURCE_DIR}/report.py"
                                         TWOSCALE_REPORT_SCRIPT_INSTALLED="report.py" TWOSCALE_REPORT_PYTHON="${TWOSCALE_REPORT_PYTHON}")
install(FILES report.py DESTINATION ${TWOSCALE_DATA_DESTINATION})
# The two subcommands live in twoscale (solver/cli/twoscale_main.cpp).
target_link_libraries(twoscale PRIVATE batch)

# Tests (label fast): the library's parts, then whole batches of the golden lap plates.
include(GoogleTest)
add_executable(batch_unit_tests tests/test_study.cpp tests/test_case_inputs.cpp tests/test_report_parts.cpp)
target_link_libraries(batch_unit_tests PRIVATE batch keyword GTest::gtest_main)
target_compile_definitions(batch_unit_tests PRIVATE BATCH_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/unit_work")
gtest_discover_tests(batch_unit_tests TEST_PREFIX "batch." PROPERTIES LABELS fast)

set(golden ${CMAKE_SOURCE_DIR}/tests/golden)
foreach(part study failures parameters)
  add_test(NAME batch_cli_${part}
           COMMAND ${CMAKE_COMMAND} -DPART=${part} -DTWOSCALE=$<TARGET_FILE:twoscale> -DGOLDEN=${golden}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${part} -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/batch_cli.cmake)
  set_tests_properties(batch_cli_${part} PROPERTIES LABELS fast TIMEOUT 120)
endforeach()
add_test(NAME batch_cli_interrupt
         COMMAND ${TWOSCALE_REPORT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/interrupt_test.py $<TARGET_FILE:twoscale> ${golden}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupt)
set_tests_properties(batch_cli_interrupt PROPERTIES LABELS fast TIMEOUT 120)
