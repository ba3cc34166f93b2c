// The parts the runner and the report are built from: the inputs hash, child processes, the
// progress line, CSV fields and the joint peaks.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/case_results.hpp"
#include "batch/child_process.hpp"
#include "batch/csv_table.hpp"
#include "batch/input_hash.hpp"
#include "batch/progress_line.hpp"
#include "batch/study_report.hpp"

namespace fs = std::filesystem;

namespace {

fs::path work_file(const std::string& name) {
  fs::create_directories(BATCH_TEST_WORK);
  return fs::path(BATCH_TEST_WORK) / name;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A finished case in `folder`: its glstat.csv rows (after the header) and a normal termination.
void finished_case(const fs::path& folder, const std::string& glstat_rows) {
  fs::remove_all(folder);
  fs::create_directories(folder / "results");
  std::ofstream(folder / "results" / "glstat.csv") << "time,dt,kinetic,internal,hourglass,contact,external_work,total,energy_ratio\n"
                                                   << glstat_rows;
  std::ofstream(folder / "results" / "messages.log") << "model ...\nnormal termination\n  cycles 10\n";
  std::ofstream(folder / "outcome.json") << R"({"status": "finished", "stage": "run", "wall_seconds": 12.5, "reason": ""})";
}

}  // namespace

TEST(InputHash, IsFnv1a64) {
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(batch::fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(batch::fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(batch::fnv1a("foobar"), 0x85944171f73967e8ULL);
  EXPECT_EQ(batch::fnv1a("bar", batch::fnv1a("foo")), batch::fnv1a("foobar"));
  EXPECT_EQ(batch::to_hex(0xaf63dc4c8601ec8cULL), "af63dc4c8601ec8c");
  const fs::path file = work_file("hash.txt");
  std::ofstream(file) << "foobar";
  EXPECT_EQ(batch::hash_file(file), batch::fnv1a("foobar"));
  EXPECT_FALSE(batch::hash_file(work_file("no such file")));
}

TEST(ChildProcess, ExitCodeOutputAndEnvironmentReachTheLog) {
  const fs::path log = work_file("child.log");
  batch::ChildProcess child =
      batch::ChildProcess::start("/bin/sh", {"-c", "echo out $BATCH_TEST_VALUE; echo err >&2; exit 3"}, {{"BATCH_TEST_VALUE", "42"}}, log);
  const batch::ExitStatus status = child.wait();
  EXPECT_EQ(status.code, 3);
  EXPECT_EQ(status.signal, 0);
  EXPECT_FALSE(status.ok());
  const std::string text = read_text(log);
  EXPECT_EQ(text.rfind("$ /bin/sh -c", 0), 0U) << text;  // the command line first
  EXPECT_NE(text.find("out 42\n"), std::string::npos) << text;
  EXPECT_NE(text.find("err\n"), std::string::npos) << text;
  EXPECT_EQ(batch::last_lines(log, 2, "| "), "| out 42\n| err");
}

TEST(ChildProcess, StopEndsAChildBySigterm) {
  batch::ChildProcess child = batch::ChildProcess::start("/bin/sleep", {"30"}, {}, work_file("sleep.log"));
  EXPECT_FALSE(child.poll());
  const batch::ExitStatus status = child.stop(5.0);
  EXPECT_EQ(status.signal, SIGTERM);
  EXPECT_EQ(status.to_string().rfind("signal 15", 0), 0U) << status.to_string();
}

TEST(ChildProcess, AProgramThatIsNotThereThrowsNamingIt) {
  try {
    batch::ChildProcess::start("/no/such/program", {}, {}, work_file("missing.log"));
    FAIL() << "started a program that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/program"), std::string::npos) << e.what();
  }
}

TEST(ProgressLine, CountsAndEta) {
  EXPECT_EQ(batch::progress_text({3, 2, 1, 4}, std::nullopt, {{10.0, {}}, {5.0, {}}}, 2),
            "cases: 3 done, 2 running, 1 failed, 4 to go; ETA --");
  // 6 cases of 60 s left, 30 s of them run already, over 2 jobs: 165 s.
  EXPECT_EQ(batch::progress_text({3, 2, 1, 4}, 60.0, {{10.0, {}}, {20.0, {}}}, 2), "cases: 3 done, 2 running, 1 failed, 4 to go; ETA 3 min");
  EXPECT_EQ(batch::progress_text({1, 1, 0, 0}, 20.0, {{5.0, {}}}, 4), "cases: 1 done, 1 running, 0 failed, 0 to go; ETA 15 s");
  // Before any case has finished, the running cases' own estimates: 40 s and 20 s left of cases
  // of 60 s and 40 s, one more of their mean 50 s to go, over 2 jobs: 55 s.
  EXPECT_EQ(batch::progress_text({0, 2, 0, 1}, std::nullopt, {{20.0, 40.0}, {20.0, 20.0}}, 2),
            "cases: 0 done, 2 running, 0 failed, 1 to go; ETA 55 s");
  // A running case's own estimate wins over the finished cases' mean.
  EXPECT_EQ(batch::progress_text({1, 1, 0, 0}, 20.0, {{5.0, 300.0}}, 1), "cases: 1 done, 1 running, 0 failed, 0 to go; ETA 5 min");
  EXPECT_EQ(batch::duration_text(7200.0), "2.0 h");
}

TEST(CsvTable, QuotedFieldsKeepTheirCommasAndQuotes) {
  const std::vector<std::string> f = batch::CsvTable::split(R"csv(3,weld,9,"no weld of size 9 (it has 4, 5)","say ""x""",)csv");
  ASSERT_EQ(f.size(), 6U);
  EXPECT_EQ(f[3], "no weld of size 9 (it has 4, 5)");
  EXPECT_EQ(f[4], "say \"x\"");
  EXPECT_EQ(f[5], "");
}

TEST(JointPeaks, PeakOfTheMagnitudeAndFailureTornAndBelowTenPercentAtTheEnd) {
  const fs::path file = work_file("jntforc.csv");
  std::ofstream(file) << "time,joint,fx,fy,fz,mx,my,mz,broken_bonds\n"
                         "0,1,0,0,0,0,0,0,0\n0,2,1,0,0,0,0,0,0\n"
                         "0.1,1,3,4,0,0,0,0,0\n0.1,2,0,2,0,0,0,0,0\n0.1,3,0,1,0,0,0,0,0\n"
                         "0.2,1,0,0,0.4,0,0,0,3\n0.2,2,0,0,1.5,0,0,0,0\n0.2,3,0,0,0.1,0,0,0,0\n"
                         "0.3,1,0,0\n";  // cut short by a run that stopped: left out
  const std::vector<batch::JointPeak> peaks = batch::joint_peaks(file);
  ASSERT_EQ(peaks.size(), 3U);
  EXPECT_EQ(peaks[0].joint, 1);
  EXPECT_DOUBLE_EQ(peaks[0].peak_force, 5.0);
  EXPECT_DOUBLE_EQ(peaks[0].time_of_peak, 0.1);
  EXPECT_DOUBLE_EQ(peaks[0].final_force, 0.4);
  EXPECT_TRUE(peaks[0].failed());  // 0.4 < 10 % of 5
  EXPECT_EQ(peaks[1].joint, 2);
  EXPECT_DOUBLE_EQ(peaks[1].peak_force, 2.0);
  EXPECT_FALSE(peaks[1].failed());  // 1.5 of 2 at the end
  EXPECT_EQ(peaks[2].joint, 3);     // unloaded, 0.1 of its 1: but no bond broke
  EXPECT_FALSE(peaks[2].failed());
}

TEST(CaseResults, CrushForceEnergyAndMeanForceFromTheHistories) {
  const fs::path folder = work_file("case_results");
  finished_case(folder, "0,1e-4,0,0,0,0,0,0,0.5\n0.25,1e-4,1,2,0,0,40,3,0.99\n0.5,1e-4,1,2,0,0,100,3,1.002\n");
  // Set 2 pushes the model in -z (the crusher moving down): the crush force is +fz's opposite.
  std::ofstream(folder / "results" / "bndout.csv") << "time,kind,set,fx,fy,fz,mx,my,mz\n"
                                                      "0.25,prescribed,2,0,0,-300,0,0,0\n0.25,prescribed,5,0,0,-900,0,0,0\n"
                                                      "0.25,spc,0,0,0,-800,0,0,0\n0.5,prescribed,2,0,0,-250,0,0,0\n";
  batch::Study study;
  study.crush_set = 2;
  study.crush_direction = batch::Axis::z;
  batch::CaseDefinition c;
  c.speed = 10.0;
  const batch::CaseResults r = batch::read_case_results(folder, study);
  EXPECT_EQ(r.status, "finished");
  EXPECT_EQ(r.peak_crush_force, 300.0);  // set 5 and the SPC rows are not the crush
  EXPECT_EQ(r.energy_absorbed, 100.0);
  EXPECT_EQ(r.energy_time, 0.5);
  EXPECT_NEAR(*r.energy_error, 0.01, 1e-12);  // the last half of the rows: the start's 0.5 left out
  EXPECT_EQ(r.crush_displacement(c), 5.0);  // 10 mm/ms for 0.5 ms
  EXPECT_EQ(r.mean_crush_force(c), 20.0);   // 100 N mm over 5 mm
  EXPECT_EQ(r.wall_seconds, 12.5);
  batch::CaseDefinition no_speed;
  EXPECT_FALSE(r.mean_crush_force(no_speed));

  // Results that do not end normally are not a finished case, whatever outcome.json says.
  std::ofstream(folder / "results" / "messages.log") << "model ...\nnumerical failure: solid 3 inverted\n";
  EXPECT_EQ(batch::read_case_results(folder, study).status, "failed");
  fs::remove(folder / "outcome.json");
  fs::remove_all(folder / "results");
  EXPECT_EQ(batch::read_case_results(folder, study).status, "not run");
}

// summary.md compares each case's energy with the first's, and calls a difference within the two
// runs' energy balance errors none: 100.05 against 100 N mm (0.05 %) with errors of 0.1 % each.
TEST(StudyReport, EnergyDifferenceWithinTheBalanceErrorsIsNone) {
  const fs::path folder = work_file("study_report");
  batch::Study study;
  for (const char* name : {"a", "b", "c"}) {
    batch::CaseDefinition c;
    c.name = name;
    study.cases.push_back(c);
  }
  finished_case(folder / "a", "0,1e-4,0,0,0,0,0,0,1\n0.5,1e-4,1,2,0,0,100,3,0.999\n");
  finished_case(folder / "b", "0,1e-4,0,0,0,0,0,0,1\n0.5,1e-4,1,2,0,0,100.05,3,1.001\n");
  finished_case(folder / "c", "0,1e-4,0,0,0,0,0,0,1\n0.5,1e-4,1,2,0,0,110,3,1.001\n");
  const batch::ReportOutcome outcome = batch::write_report(study, folder, batch::report_script());
  EXPECT_TRUE(outcome.table_problem.empty()) << outcome.table_problem;  // the plots need cases.json: not this test's
  const std::string summary = read_text(folder / "summary.md");
  EXPECT_NE(summary.find("- b absorbs more energy than a: 100 against 100 N mm (+0.05 %), within the runs' energy balance errors "
                         "(0.2 %): no difference\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("- c absorbs more energy than a: 110 against 100 N mm (+10 %)\n"), std::string::npos) << summary;
}
