# Golden-deck regression tests (golden.cmake says what each compares). `ninja golden-regenerate`
# rewrites the checked-in decks after a deliberate change and prints what changed.
set(golden_cases lap_plates hat_flange)
foreach(case ${golden_cases})
  add_test(NAME golden_${case}
           COMMAND ${CMAKE_COMMAND} -DMODE=check -DCASE=${case} -DJOINTGEN=$<TARGET_FILE:jointgen> -DDECK=$<TARGET_FILE:deck>
                   -DTWOSCALE=$<TARGET_FILE:twoscale> -DPYTHON=${DEBIAN_PYTHON3_FOR_DECKS} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
  set_tests_properties(golden_${case} PROPERTIES LABELS fast ENVIRONMENT OMP_NUM_THREADS=1)
  list(APPEND regenerate COMMAND ${CMAKE_COMMAND} -DMODE=regenerate -DCASE=${case} -DJOINTGEN=$<TARGET_FILE:jointgen>
       -DDECK=$<TARGET_FILE:deck> -DTWOSCALE=$<TARGET_FILE:twoscale> -DPYTHON=${DEBIAN_PYTHON3_FOR_DECKS}
       -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regenerate -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
endforeach()
add_custom_target(golden-regenerate ${regenerate} DEPENDS jointgen deck twoscale
                  COMMENT "regenerating the golden decks in ${CMAKE_CURRENT_SOURCE_DIR}" VERBATIM)
# The lap_plates joints against numbers worked out by hand (check_by_hand.py): ids, the ring
# formula's node and element counts, every meso part's volume and the rigid bolt's mass.
add_test(NAME golden_lap_plates_by_hand COMMAND ${DEBIAN_PYTHON3_FOR_DECKS} ${CMAKE_CURRENT_SOURCE_DIR}/check_by_hand.py ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(golden_lap_plates_by_hand PROPERTIES LABELS fast)
