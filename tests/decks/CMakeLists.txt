# Deck corpora: the shared external decks (read, round trip) and the project's malformed decks
# (each error named at its line and field).
add_executable(deck_corpus_tests test_external_decks.cpp test_known_keywords.cpp test_malformed_decks.cpp)
target_link_libraries(deck_corpus_tests PRIVATE keyword GTest::gtest_main)
target_compile_definitions(deck_corpus_tests PRIVATE
  TWOSCALE_SHARED_DIR="${TWOSCALE_SHARED_DIR}"
  TWOSCALE_MALFORMED_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed"
  TWOSCALE_KNOWN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/known")
# Labels on the folder: gtest_discover_tests splits a LABELS list (CMake issue 17812).
gtest_discover_tests(deck_corpus_tests DISCOVERY_TIMEOUT 60)
set_property(DIRECTORY APPEND PROPERTY LABELS fast sanitize)

# The deck command's exit codes and its promise to write nothing when the input is bad.
set(malformed ${CMAKE_CURRENT_SOURCE_DIR}/malformed)
set(tour ${CMAKE_SOURCE_DIR}/examples/keyword_tour/tube.k)
function(deck_cli_test name expect)
  cmake_parse_arguments(arg "" "ABSENT;OUTPUT_HAS;UNCHANGED" "" ${ARGN})
  string(REPLACE ";" "|" command "$<TARGET_FILE:deck>;${arg_UNPARSED_ARGUMENTS}")
  add_test(NAME deck_cli_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" -DEXPECT=${expect} "-DABSENT=${arg_ABSENT}"
                   "-DOUTPUT_HAS=${arg_OUTPUT_HAS}" "-DUNCHANGED=${arg_UNCHANGED}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_code.cmake)
  set_tests_properties(deck_cli_${name} PROPERTIES LABELS fast)
endfunction()
deck_cli_test(check_clean 0 check ${tour})
deck_cli_test(version 0 --version OUTPUT_HAS "deck ${PROJECT_VERSION} (commit ")
# What is not a deck: text without a keyword is an error, and two such files are not "equal"
# (deck diff exit 2, not 0); an empty file is a warning.
deck_cli_test(check_empty_file 0 check ${malformed}/empty.k OUTPUT_HAS "empty.k:1:1: warning: the file is empty")
deck_cli_test(check_without_keywords 2 check ${malformed}/no_keyword.k OUTPUT_HAS "no_keyword.k:1:1: error: no keyword in the file")
deck_cli_test(diff_without_keywords 2 diff ${malformed}/empty.k ${malformed}/no_keyword.k OUTPUT_HAS "no_keyword.k:1:1: error: no keyword in the file")
# -I takes one folder each time it is given: the deck after it is the input, not a second folder.
deck_cli_test(include_path_takes_one_folder 0 format -I ${malformed} ${tour} -o ${CMAKE_CURRENT_BINARY_DIR}/tour_include_path.k)
# An output that is the input or one of its includes is refused, and the file stays as it was
# (a copy of the keyword tour in the build tree, so that a failure cannot touch the source).
set(tour_copy ${CMAKE_CURRENT_BINARY_DIR}/tour_copy)
configure_file(${CMAKE_SOURCE_DIR}/examples/keyword_tour/tube.k ${tour_copy}/tube.k COPYONLY)
configure_file(${CMAKE_SOURCE_DIR}/examples/keyword_tour/tube_mesh.k ${tour_copy}/tube_mesh.k COPYONLY)
deck_cli_test(format_over_an_include 2 format ${tour_copy}/tube.k -o ${tour_copy}/tube_mesh.k
              UNCHANGED ${tour_copy}/tube_mesh.k OUTPUT_HAS "is a file the deck includes")
deck_cli_test(flatten_over_the_input 2 flatten ${tour_copy}/tube.k -o ${tour_copy}/../tour_copy/tube.k
              UNCHANGED ${tour_copy}/tube.k OUTPUT_HAS "is the input deck")
deck_cli_test(check_errors 2 check ${malformed}/many_errors.k
              OUTPUT_HAS "many_errors.k:17:45: error: *BOUNDARY_PRESCRIBED_MOTION_SET sf: undefined parameter 'scale' ('&scale')")
deck_cli_test(format_bad_input_writes_nothing 2 format ${malformed}/bad_real.k -o ${CMAKE_CURRENT_BINARY_DIR}/bad_real_formatted.k
              ABSENT ${CMAKE_CURRENT_BINARY_DIR}/bad_real_formatted.k)
deck_cli_test(flatten_bad_input_writes_nothing 2 flatten ${malformed}/include_missing.k -o ${CMAKE_CURRENT_BINARY_DIR}/missing_flat.k
              ABSENT ${CMAKE_CURRENT_BINARY_DIR}/missing_flat.k)
deck_cli_test(missing_file 2 check ${CMAKE_CURRENT_BINARY_DIR}/no_such_deck.k)
deck_cli_test(unknown_subcommand 2 frobnicate)
deck_cli_test(diff_different 1 diff ${tour} ${CMAKE_CURRENT_SOURCE_DIR}/known/every_known_keyword.k
              OUTPUT_HAS "*NODE nid=1: tc: 0 vs 7")
deck_cli_test(diff_input_error 2 diff ${tour} ${malformed}/bad_integer.k)
deck_cli_test(diff_equal 0 diff ${tour} ${tour} OUTPUT_HAS "decks are equal")
deck_cli_test(stats_json 0 stats --json ${tour} OUTPUT_HAS "\"nodes\": {")
