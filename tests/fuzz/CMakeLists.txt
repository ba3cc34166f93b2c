# libFuzzer targets: only with -DTWOSCALE_FUZZ=ON and clang, in a build folder of their own:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DTWOSCALE_FUZZ=ON \
#       -DTWOSCALE_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   ninja -C build-fuzz fuzz_reader fuzz_model && ctest --test-dir build-fuzz -R '^fuzz_'
# fuzz_reader: the keyword reader and writer (seeds in corpus/). fuzz_model: the reader, the model
# builder and the two-scale system's set-up, what `twoscale run` does before the first cycle
# (seeds in corpus_model/). The keyword and solver sources are compiled a second time,
# instrumented (fuzzer-no-link + ASan + UBSan), into keyword_fuzz and solver_fuzz; the rest of
# the project is built as usual.
# fuzz_model as measured (clang 14, one worker at nice 19 on a 2-core machine, -timeout=10
# -rss_limit_mb=2048): six runs found six inputs that read outside a vector or cast a real beyond
# int in the model builder, each fixed with a ModelBuilder test; the run after the last fix went
# 10 minutes, 1,099,930 executions (1,830/s), 9,613 coverage edges, without a finding.
# corpus_model/ is the 14 seeds plus what the runs grew, merged by edges alone
# (-merge=1 -use_counters=0: 712 inputs, 0.7 MB).
if(NOT TWOSCALE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TWOSCALE_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ "
                      "in a separate build folder (build-fuzz)")
endif()

set(TWOSCALE_FUZZ_SANITIZERS address,undefined)
set(_fuzz_common_flags -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# <target>_fuzz: the target again, from its own source list, include directories, definitions and
# libraries, compiled instrumented, so the instrumentation stays out of the target itself. A
# library it links that has an instrumented copy already (keyword -> keyword_fuzz) is replaced by
# that copy, so the coverage libFuzzer sees reaches through it.
function(twoscale_fuzz_library target)
  get_target_property(_dir ${target} SOURCE_DIR)
  get_target_property(_sources ${target} SOURCES)
  list(TRANSFORM _sources PREPEND "${_dir}/" REGEX "^[^/]")
  set(_copy ${target}_fuzz)
  add_library(${_copy} STATIC ${_sources})
  foreach(_property INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES COMPILE_DEFINITIONS
                    INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_FEATURES LINK_LIBRARIES)
    get_target_property(_value ${target} ${_property})
    if(NOT _value)
      continue()
    endif()
    if(_property STREQUAL "LINK_LIBRARIES")
      foreach(_library IN LISTS _value)
        if(TARGET ${_library}_fuzz)
          set(_library ${_library}_fuzz)
        endif()
        target_link_libraries(${_copy} PUBLIC ${_library})
      endforeach()
    else()
      set_property(TARGET ${_copy} PROPERTY ${_property} ${_value})
    endif()
  endforeach()
  target_compile_options(${_copy} PRIVATE -fsanitize=fuzzer-no-link,${TWOSCALE_FUZZ_SANITIZERS}
                                          ${_fuzz_common_flags})
endfunction()

twoscale_fuzz_library(keyword)
twoscale_fuzz_library(solver)

set(_fuzz_environment "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"
                      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# A fuzzer <name> from <name>.cpp linking <library>, with its seed corpus in <corpus>/ and three
# tests: <name>_60s (label slow) fuzzes for a minute, <name>_seeds (fast) runs every seed once.
# libFuzzer adds what it finds to its first corpus folder: <name>_60s runs on a copy in the build
# tree so the seed corpus in the source tree is never written to. Crashes go to artifacts/<name>/.
function(twoscale_fuzzer name library corpus)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${TWOSCALE_FUZZ_SANITIZERS} ${_fuzz_common_flags})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${TWOSCALE_FUZZ_SANITIZERS})

  set(_run_corpus ${CMAKE_CURRENT_BINARY_DIR}/${corpus})
  set(_artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(MAKE_DIRECTORY ${_artifacts})
  add_test(NAME ${name}_corpus_copy
           COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/${corpus} ${_run_corpus})
  set_tests_properties(${name}_corpus_copy PROPERTIES LABELS slow FIXTURES_SETUP ${name}_corpus)

  add_test(NAME ${name}_60s
           COMMAND ${name} -max_total_time=60 -timeout=10 -rss_limit_mb=2048
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/keyword.dict -artifact_prefix=${_artifacts}/
                   -print_final_stats=1 ${_run_corpus}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name}_60s PROPERTIES LABELS slow FIXTURES_REQUIRED ${name}_corpus TIMEOUT 300
                                              ENVIRONMENT "${_fuzz_environment}")

  # Files, not a folder: nothing is written; a quick regression check of the corpus.
  file(GLOB _seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${corpus}/*)
  if(_seeds)
    add_test(NAME ${name}_seeds COMMAND ${name} -timeout=10 ${_seeds} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${name}_seeds PROPERTIES LABELS fast TIMEOUT 120 ENVIRONMENT "${_fuzz_environment}")
  endif()
endfunction()

twoscale_fuzzer(fuzz_reader keyword_fuzz corpus)
twoscale_fuzzer(fuzz_model solver_fuzz corpus_model)
