// The CASES file: what a good one resolves to, and that each kind of mistake is reported with its
// file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "batch/study.hpp"
#include "batch/study_manifest.hpp"

namespace fs = std::filesystem;

namespace {

// A folder with a deck and a connection file (their contents do not matter to the reader) and
// the CASES text given.
fs::path study_folder(const std::string& name, const std::string& cases) {
  const fs::path folder = fs::path(BATCH_TEST_WORK) / name;
  fs::remove_all(folder);
  fs::create_directories(folder / "db");
  std::ofstream(folder / "tube.k") << "*KEYWORD\n*END\n";
  std::ofstream(folder / "joints.csv") << "id,type,size,x,y,z\n1,bolt,M6,0,0,0\n";
  std::ofstream(folder / "cases.toml") << cases;
  return folder / "cases.toml";
}

const std::string kHeader = "schema = 1\ndeck = \"tube.k\"\nconnections = \"joints.csv\"\n";

std::string all(const std::vector<batch::InputProblem>& problems) {
  std::string s;
  for (const auto& p : problems) s += p.to_string() + "\n";
  return s;
}

}  // namespace

TEST(Study, ResolvesEachCaseFromItsOwnValuesThenTheFileDefaults) {
  const fs::path file = study_folder("good", kHeader + R"(database = "db"
resolution = "medium"
end_time = 0.5
crush_set = 2
crush_direction = "x"
speed = 10.0
[joints]
1 = "1"
6 = "1'"
[[case]]
name = "case_I"
[[case]]
name = "case_II"
joints = { 3 = "screw-M6", 8 = "weld-5" }
parameters = { vel = 12.0, n = 3, label = "fast" }
resolution = "fine"
end_time = 1.0
speed = 12
)");
  std::vector<batch::InputProblem> problems;
  const batch::Study study = batch::read_study(file, {}, problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  EXPECT_EQ(study.deck, file.parent_path() / "tube.k");
  EXPECT_EQ(study.database, file.parent_path() / "db");
  EXPECT_EQ(study.crush_set, 2);
  EXPECT_EQ(study.crush_direction, batch::Axis::x);
  EXPECT_EQ(study.joint_name(6), "1'");
  EXPECT_EQ(study.joint_name(9), "9");
  ASSERT_EQ(study.cases.size(), 2U);
  const batch::CaseDefinition& first = study.cases[0];
  EXPECT_EQ(first.resolution, "medium");
  EXPECT_EQ(first.end_time, 0.5);
  EXPECT_EQ(first.speed, 10.0);
  const batch::CaseDefinition& second = study.cases[1];
  EXPECT_EQ(second.resolution, "fine");
  EXPECT_EQ(second.end_time, 1.0);
  EXPECT_EQ(second.speed, 12.0);
  ASSERT_EQ(second.joints.size(), 2U);
  EXPECT_EQ(second.joints.at(3).family, "screw");
  EXPECT_EQ(second.joints.at(3).size, "M6");
  EXPECT_EQ(second.joints.at(8).family, "weld");
  EXPECT_EQ(second.joints.at(8).size, "5");
  EXPECT_EQ(std::get<double>(second.parameters.at("vel").value), 12.0);
  EXPECT_EQ(std::get<std::int64_t>(second.parameters.at("n").value), 3);
  EXPECT_EQ(std::get<std::string>(second.parameters.at("label").value), "fast");

  // --resolution and --end-time replace every case's.
  const batch::Study coarse = batch::read_study(file, {"coarse", 0.125}, problems);
  EXPECT_EQ(coarse.cases[0].resolution, "coarse");
  EXPECT_EQ(coarse.cases[1].resolution, "coarse");
  EXPECT_EQ(coarse.cases[0].end_time, 0.125);
  EXPECT_EQ(coarse.cases[1].end_time, 0.125);
}

// Without a resolution anywhere, a case takes jointgen's default, medium (docs/performance.md
// says why: the run-time-against-error study).
TEST(Study, TheDefaultResolutionIsJointgensMedium) {
  const fs::path file = study_folder("default_resolution", kHeader + "[[case]]\nname = \"a\"\n");
  std::vector<batch::InputProblem> problems;
  const batch::Study study = batch::read_study(file, {}, problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  EXPECT_EQ(study.cases.at(0).resolution, "medium");
}

TEST(Study, DefinitionTextChangesWithEveryResolvedValue) {
  batch::CaseDefinition c;
  c.name = "a";
  const std::string base = batch::case_definition_text(c);
  batch::CaseDefinition later = c;
  later.end_time = 0.25;
  batch::CaseDefinition finer = c;
  finer.resolution = "fine";
  batch::CaseDefinition swapped = c;
  swapped.joints[3] = {"weld", "4", 0};
  EXPECT_NE(batch::case_definition_text(later), base);
  EXPECT_NE(batch::case_definition_text(finer), base);
  EXPECT_NE(batch::case_definition_text(swapped), base);
  EXPECT_EQ(batch::case_definition_text(c), base);
}

TEST(Study, UnknownKeyIsReportedWithFileLineAndKey) {
  const fs::path file = study_folder("bad_key", kHeader + "speeed = 10.0\n[[case]]\nname = \"a\"\nvelocity = 3\n");
  std::vector<batch::InputProblem> problems;
  batch::read_study(file, {}, problems);
  ASSERT_EQ(problems.size(), 2U) << all(problems);
  EXPECT_EQ(problems[0].line, 4);
  EXPECT_EQ(problems[0].field, "speeed");
  EXPECT_EQ(problems[0].to_string().rfind(file.string() + ":4: speeed: unknown key", 0), 0U) << problems[0].to_string();
  EXPECT_EQ(problems[1].line, 7);
  EXPECT_EQ(problems[1].field, "case[1].velocity");
}

TEST(Study, EachBadValueIsOneProblemAtItsLine) {
  const fs::path file = study_folder("bad_values", R"(schema = 1
deck = "missing.k"
connections = "joints.csv"
resolution = "ultra"
crush_direction = "w"
end_time = -1
[[case]]
name = "a b"
[[case]]
name = "ok"
joints = { 3 = "rivet-5", x = "weld-5" }
[[case]]
name = "ok"
)");
  std::vector<batch::InputProblem> problems;
  batch::read_study(file, {}, problems);
  std::map<int, std::string> at;
  for (const auto& p : problems) at[p.line] += p.field + ";";
  EXPECT_EQ(at[2], "deck;");
  EXPECT_EQ(at[4], "resolution;");
  EXPECT_EQ(at[5], "crush_direction;");
  EXPECT_EQ(at[6], "end_time;");
  EXPECT_EQ(at[8], "case[1].name;");
  EXPECT_EQ(at[11], "case[2].joints.3;case[2].joints.x;");
  EXPECT_EQ(at[13], "case[3].name;");  // named twice
  EXPECT_EQ(problems.size(), 8U) << all(problems);
}

TEST(Study, SyntaxErrorNamesItsLine) {
  const fs::path file = study_folder("syntax", kHeader + "[[case]]\nname = \"a\nresolution = \"fine\"\n");
  std::vector<batch::InputProblem> problems;
  batch::read_study(file, {}, problems);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].line, 5) << problems[0].to_string();
}

TEST(Study, NoCasesIsAProblem) {
  const fs::path file = study_folder("no_cases", kHeader);
  std::vector<batch::InputProblem> problems;
  batch::read_study(file, {}, problems);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].field, "case");
}
