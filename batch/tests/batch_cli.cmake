# `twoscale batch` and `twoscale report` on the golden lap plates (tests/golden/lap_plates: joints
# 1 bolt M6, 2 screw M5, 3 weld 5; the small joint database tests/golden/database), 0.005 ms runs.
# cmake -P with PART, TWOSCALE, GOLDEN (tests/golden), WORK (emptied first):
#   study       two cases (the second with joint 3 a weld-4) finish: 2 x 3 joint peaks with numbers,
#               a summary naming both and comparing their energy, the plots; a rerun skips both
#               (their results stay), --force runs both again, a changed case runs alone;
#               `twoscale report` draws the plots again;
#   failures    a case naming an entry the database lacks fails with jointgen's reason while the
#               other finishes; a misspelt key and a joint id the connection file lacks are input
#               errors (exit 2, file:line, nothing run);
#   parameters  a deck with *PARAMETER vel (the prescribed motion's SF) and its body in an include:
#               a case with vel = 20 absorbs more energy than one with the deck's 10; a parameter
#               the deck lacks is an input error naming it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${GOLDEN}/lap_plates/lap_plates.k ${GOLDEN}/lap_plates/lap_plates.csv DESTINATION ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/CliChecks.cmake)
set(RUN_IN ${WORK})
function(run_twoscale expect)
  run_checked(${expect} ${TWOSCALE} ${ARGN})
  set(output "${output}" PARENT_SCOPE)
endfunction()
function(expect_png file)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "${file} was not drawn")
  endif()
  file(SIZE ${file} size)
  file(READ ${file} signature LIMIT 8 HEX)
  if(size LESS 1000 OR NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${file} is not a PNG with a picture (${size} bytes, starts ${signature})")
  endif()
endfunction()

# The CASES file's shared part (13 lines): the lap plates pulled at 10 mm/ms along x by set 2.
set(header "schema = 1
deck = \"lap_plates.k\"
connections = \"lap_plates.csv\"
database = \"${GOLDEN}/database\"
resolution = \"coarse\"
end_time = 0.005
crush_set = 2
crush_direction = \"x\"
speed = 10.0
[joints]
1 = \"bolt\"
2 = \"screw\"
3 = \"weld\"
")
set(number "-?[0-9][0-9.e+-]*")

if(PART STREQUAL "study")
  file(WRITE ${WORK}/cases.toml "${header}[[case]]\nname = \"base\"\n[[case]]\nname = \"weld4\"\njoints = { 3 = \"weld-4\" }\n")
  run_twoscale(0 batch cases.toml -o out --jobs 2)
  expect_match("${output}" "base: finished" "first batch")
  expect_match("${output}" "weld4: finished" "first batch")
  expect_match("${output}" "cases: 2 done, 0 running, 0 failed, 0 to go; ETA 0 s" "the last progress line")
  file(STRINGS ${WORK}/out/joint_peaks.csv peaks)
  list(LENGTH peaks rows)
  if(NOT rows EQUAL 7)
    message(FATAL_ERROR "joint_peaks.csv: ${rows} lines, expected a header and 2 x 3 rows:\n${peaks}")
  endif()
  list(GET peaks 0 peaks_header)
  expect_match("${peaks_header}" "^case,joint,peak_force,time_of_peak,failed$" "joint_peaks.csv header")
  list(SUBLIST peaks 1 -1 peak_rows)
  foreach(row ${peak_rows})
    expect_match("${row}" "^(base|weld4),(bolt|screw|weld),${number},${number},[01]$" "joint_peaks.csv row")
  endforeach()
  foreach(case base weld4)
    foreach(joint bolt screw weld)
      expect_match("${peaks}" "${case},${joint}," "joint_peaks.csv")
    endforeach()
  endforeach()
  file(READ ${WORK}/out/weld4/connections.csv swapped)
  expect_match("${swapped}" "\n3,weld,4,66,15,0.5\n" "weld4's connection file")
  expect_match("${swapped}" "\n2,screw,M5,45,15,0.5\n" "weld4's connection file")
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/lap_plates.csv ${WORK}/out/base/connections.csv RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "the base case's connection file is not the CASES file's")
  endif()
  file(READ ${WORK}/out/weld4/joined.connections.csv realized)
  expect_match("${realized}" "\n3,weld,4,[^\n]*,realized," "jointgen's report of weld4")
  file(READ ${WORK}/out/summary.md summary)
  # The crush displacement: 10 mm/ms times the time of glstat.csv's last row (the state before the
  # run's last step, t = 0.0048...: a step is 1.3e-4 ms, the end 0.005).
  expect_match("${summary}" "\\| base \\| finished \\| ${number} \\| ${number} \\| ${number} \\| 0.048[0-9]* \\|" "summary.md")
  expect_match("${summary}" "\\| weld4 \\| finished \\|" "summary.md")
  expect_match("${summary}" "Report by twoscale [0-9.]+ \\(commit [^)]+\\)\\." "summary.md names the program")
  expect_match("${summary}" "- weld4 absorbs (more|less) energy than base: ${number} against ${number} N mm \\([+-][0-9.]+ %\\)" "summary.md")
  file(READ ${WORK}/out/summary.csv summary_csv)
  expect_match("${summary_csv}" "^case,status,peak_crush_force,mean_crush_force,energy_absorbed,crush_displacement,joints_failed,wall_time,peak_force_bolt,time_of_peak_bolt,"
               "summary.csv header")
  expect_match("${summary_csv}" "\nbase,finished,${number},${number},${number},0.048[0-9]*,[0-3],${number}," "summary.csv")
  foreach(png crush_force energy joint_forces_base joint_forces_weld4)
    expect_png(${WORK}/out/${png}.png)
  endforeach()

  # Unchanged inputs: both skipped, their results left as they are.
  file(WRITE ${WORK}/out/base/results/kept "from the first batch")
  run_twoscale(0 batch cases.toml -o out --jobs 2)
  expect_match("${output}" "base: up to date" "second batch")
  expect_match("${output}" "weld4: up to date" "second batch")
  expect_no_match("${output}" "finished in" "second batch")
  if(NOT EXISTS ${WORK}/out/base/results/kept)
    message(FATAL_ERROR "an up-to-date case's results were touched")
  endif()
  run_twoscale(0 batch cases.toml -o out --force --jobs 2)
  expect_match("${output}" "base: finished in" "--force")
  expect_match("${output}" "weld4: finished in" "--force")
  if(EXISTS ${WORK}/out/base/results/kept)
    message(FATAL_ERROR "--force left the old results")
  endif()
  # One case changed (its end time): it alone runs.
  file(WRITE ${WORK}/cases.toml "${header}[[case]]\nname = \"base\"\n[[case]]\nname = \"weld4\"\njoints = { 3 = \"weld-4\" }\nend_time = 0.004\n")
  run_twoscale(0 batch cases.toml -o out --jobs 2)
  expect_match("${output}" "base: up to date" "changed case")
  expect_match("${output}" "weld4: finished in" "changed case")

  file(REMOVE ${WORK}/out/crush_force.png ${WORK}/out/energy.png ${WORK}/out/joint_forces_base.png ${WORK}/out/joint_forces_weld4.png
       ${WORK}/out/summary.md)
  run_twoscale(0 report out)
  foreach(png crush_force energy joint_forces_base joint_forces_weld4)
    expect_png(${WORK}/out/${png}.png)
  endforeach()
  file(READ ${WORK}/out/summary.md summary)
  expect_match("${summary}" "\\| weld4 \\| finished \\| ${number} \\| ${number} \\| ${number} \\| 0.03[89][0-9]* \\|" "summary.md redrawn")
  run_twoscale(2 report .)  # not a batch's folder

elseif(PART STREQUAL "failures")
  file(WRITE ${WORK}/cases.toml "${header}[[case]]\nname = \"good\"\n[[case]]\nname = \"bad\"\njoints = { 3 = \"weld-9\" }\n")
  run_twoscale(1 batch cases.toml -o out --jobs 2)
  expect_match("${output}" "bad: failed: jointgen exit 1: joint 3 \\(weld 9\\): failed: no weld of size 9 in the joint database" "unknown entry")
  expect_match("${output}" "jointgen.log:\n(  \\| [^\n]*\n)*  \\| [^\n]*connections.csv:4: error: weld 9 3: no weld of size 9" "the last lines of its log")
  expect_match("${output}" "good: finished in" "the other case")
  expect_match("${output}" "2 cases: 1 finished \\(0 up to date\\), 1 failed" "the batch's last line")
  file(READ ${WORK}/out/good/results/messages.log log)
  expect_match("${log}" "\nnormal termination\n" "the case that finished")
  if(EXISTS ${WORK}/out/bad/inputs.hash OR NOT EXISTS ${WORK}/out/good/inputs.hash)
    message(FATAL_ERROR "inputs.hash: only a case that finished has one")
  endif()
  file(READ ${WORK}/out/summary.md summary)
  expect_match("${summary}" "\\| bad \\| failed \\| -- \\|" "summary.md marks the failed case")
  expect_match("${summary}" "- bad \\(failed\\): jointgen exit 1: joint 3 \\(weld 9\\)" "summary.md says why")
  expect_match("${summary}" "- bad: no comparison \\(failed\\)" "summary.md")
  file(STRINGS ${WORK}/out/joint_peaks.csv peaks)
  list(LENGTH peaks rows)
  if(NOT rows EQUAL 4 OR "${peaks}" MATCHES "bad,")
    message(FATAL_ERROR "joint_peaks.csv: the finished case's 3 joints only, not\n${peaks}")
  endif()

  string(REPLACE "speed = 10.0\n" "speed = 10.0\nspeeed = 12.0\n" bad_key_header "${header}")
  file(WRITE ${WORK}/cases_bad_key.toml "${bad_key_header}[[case]]\nname = \"a\"\n")
  run_twoscale(2 batch cases_bad_key.toml -o bad_key)
  expect_match("${output}" "cases_bad_key.toml:10: speeed: unknown key" "a misspelt key")
  expect_match("${output}" "1 problem\\(s\\): nothing was run" "a misspelt key")
  file(WRITE ${WORK}/cases_unknown_joint.toml "${header}[[case]]\nname = \"a\"\n[[case]]\nname = \"b\"\njoints = { 7 = \"weld-4\" }\n")
  run_twoscale(2 batch cases_unknown_joint.toml -o unknown_joint)
  expect_match("${output}" "cases_unknown_joint.toml:18: case\\[2\\].joints.7: no joint 7 in [^\n]*lap_plates.csv" "a joint the file lacks")
  if(EXISTS ${WORK}/bad_key OR EXISTS ${WORK}/unknown_joint)
    message(FATAL_ERROR "an input error left an output folder")
  endif()

elseif(PART STREQUAL "parameters")
  # The golden deck with the prescribed motion's SF as &vel, defined by the main file, which
  # includes the rest.
  file(READ ${WORK}/lap_plates.k body)
  string(REPLACE "         2         1         0         1        10\n" "         2         1         0         1      &vel\n" body "${body}")
  if(NOT body MATCHES "&vel")
    message(FATAL_ERROR "the golden deck's prescribed motion is not where this test expects it")
  endif()
  file(WRITE ${WORK}/decks/lap_body.k "${body}")
  file(WRITE ${WORK}/decks/lap_vel.k "*KEYWORD\n*PARAMETER\nR vel           10.0\n*INCLUDE\nlap_body.k\n*END\n")
  string(REPLACE "deck = \"lap_plates.k\"" "deck = \"decks/lap_vel.k\"" vel_header "${header}")
  file(WRITE ${WORK}/cases.toml "${vel_header}[[case]]\nname = \"slow\"\n[[case]]\nname = \"fast\"\nparameters = { vel = 20.0 }\nspeed = 20.0\n")
  run_twoscale(0 batch cases.toml -o out --jobs 2)
  file(READ ${WORK}/out/fast/deck.k deck)
  expect_match("${deck}" "\nR vel           20.0\n" "fast's deck")
  expect_match("${deck}" "\\*INCLUDE\n${WORK}/decks/lap_body.k\n" "fast's deck includes the original body")
  file(READ ${WORK}/out/summary.md summary)
  expect_match("${summary}" "- fast absorbs more energy than slow" "twice the speed")
  expect_match("${summary}" "\\| fast \\| finished \\| ${number} \\| ${number} \\| ${number} \\| 0.09[6-9][0-9]* \\|" "fast's crush displacement")

  file(WRITE ${WORK}/cases_bad_parameter.toml "${vel_header}[[case]]\nname = \"a\"\nparameters = { velocity = 3.0 }\n")
  run_twoscale(2 batch cases_bad_parameter.toml -o bad_parameter)
  expect_match("${output}" "cases_bad_parameter.toml:16: case\\[1\\].parameters.velocity: the deck [^\n]*lap_vel.k defines no parameter 'velocity'"
               "a parameter the deck lacks")
else()
  message(FATAL_ERROR "PART must be study, failures or parameters")
endif()
