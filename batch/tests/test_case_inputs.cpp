// A case's inputs: its connection file (entries replaced, every other byte kept) and its deck (the
// base main file with parameters set and includes still found), read back through the keyword
// library as the tools read them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "batch/connection_table.hpp"
#include "batch/deck_template.hpp"
#include "keyword/reader.hpp"

namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path folder = fs::path(BATCH_TEST_WORK) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const keyword::Parameter* parameter(const keyword::Deck& deck, const std::string& name) {
  for (const keyword::Parameter& p : deck.parameters().all())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

TEST(ConnectionTable, ReplacesTypeAndSizeOfTheRowsNamedOnly) {
  const fs::path folder = fresh("connections");
  const std::string text = "id,type,size,x,y,z,parts\n# lap joint\n1,bolt,M6,22,15,0.5,1;2\n2,screw,M5,45,15,0.5\n3,weld,5,66,15,0.5 # last\n";
  std::ofstream(folder / "joints.csv") << text;
  std::vector<batch::InputProblem> problems;
  const batch::ConnectionTable table = batch::ConnectionTable::read(folder / "joints.csv", problems);
  ASSERT_TRUE(problems.empty());
  EXPECT_TRUE(table.has(1));
  EXPECT_TRUE(table.has(3));
  EXPECT_FALSE(table.has(7));
  EXPECT_EQ(table.with_entries({}), text);
  const std::string swapped = table.with_entries({{3, {"weld", "4", 0}}, {1, {"screw", "M6", 0}}});
  EXPECT_EQ(swapped, "id,type,size,x,y,z,parts\n# lap joint\n1,screw,M6,22,15,0.5,1;2\n2,screw,M5,45,15,0.5\n3,weld,4,66,15,0.5 # last\n");
}

TEST(ConnectionTable, RowWithABadIdIsAProblemAtItsLine) {
  const fs::path folder = fresh("connections_bad");
  std::ofstream(folder / "joints.csv") << "id,type,size,x,y,z\n1,bolt,M6,0,0,0\nx2,bolt,M6,1,0,0\n";
  std::vector<batch::InputProblem> problems;
  batch::ConnectionTable::read(folder / "joints.csv", problems);
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_EQ(problems[0].line, 3);
}

TEST(DeckTemplate, SetsFixedFreeAndExpressionParametersAndKeepsIncludesFound) {
  const fs::path base = fresh("deck_base"), out = fresh("deck_case");
  fs::create_directories(base / "parts");
  std::ofstream(base / "body.k") << "*KEYWORD\n*TITLE\nbody\n*END\n";
  std::ofstream(base / "parts" / "more.k") << "*KEYWORD\n*END\n";
  const std::string main_text =
      "*KEYWORD\n"
      "*PARAMETER\n"
      "R vel     " "      10.0" "I n       " "         3\n"  // fixed: 10-column fields
      "*PARAMETER\n"
      "R thick,1.5,C tag,old\n"
      "*PARAMETER_EXPRESSION\n"
      "R twice   2.0*&vel\n"
      "*INCLUDE_PATH\n"
      "parts\n"
      "*INCLUDE\n"
      "body.k\n"
      "*INCLUDE\n"
      "more.k\n"
      "$ a comment that stays\n"
      "*END\n";
  std::ofstream(base / "main.k") << main_text;
  std::vector<batch::InputProblem> problems;
  const batch::DeckTemplate deck = batch::DeckTemplate::read(base / "main.k", problems);
  ASSERT_TRUE(problems.empty());

  batch::CaseDefinition c;
  c.name = "fast";
  c.parameters = {{"VEL", {12.5, 1}}, {"n", {std::int64_t{4}, 2}}, {"thick", {std::int64_t{2}, 3}}, {"tag", {std::string("new"), 4}},
                  {"twice", {30.0, 5}}};
  deck.check(c, "case[1]", base / "cases.toml", problems);
  ASSERT_TRUE(problems.empty()) << problems[0].to_string();
  ASSERT_EQ(deck.write(c.parameters, out / "deck.k"), "");

  const std::string copy = read_text(out / "deck.k");
  EXPECT_NE(copy.find("R vel     " "      12.5" "I n       " "         4\n"), std::string::npos) << copy;  // same columns
  EXPECT_NE(copy.find("R thick,2.0,C tag,new\n"), std::string::npos) << copy;
  EXPECT_NE(copy.find("R twice   30.0\n"), std::string::npos) << copy;
  EXPECT_NE(copy.find("\n" + (base / "body.k").string() + "\n"), std::string::npos) << copy;
  EXPECT_NE(copy.find("\n" + (base / "parts").string() + "\n"), std::string::npos) << copy;
  EXPECT_NE(copy.find("\nmore.k\n"), std::string::npos) << copy;  // found through the include path, which now is absolute
  EXPECT_NE(copy.find("$ a comment that stays\n"), std::string::npos);

  // As the tools read it: from its own folder, every include found, the values set.
  keyword::Diagnostics diagnostics;
  const keyword::Deck read = keyword::read_deck((out / "deck.k").string(), diagnostics);
  for (const auto& d : diagnostics.all())
    if (d.severity == keyword::Severity::error) ADD_FAILURE() << keyword::to_string(d);
  EXPECT_EQ(read.files().size(), 3U);
  ASSERT_NE(parameter(read, "vel"), nullptr);
  EXPECT_EQ(std::get<double>(parameter(read, "vel")->value), 12.5);
  EXPECT_EQ(std::get<std::int64_t>(parameter(read, "n")->value), 4);
  EXPECT_EQ(std::get<double>(parameter(read, "thick")->value), 2.0);
  EXPECT_EQ(std::get<std::string>(parameter(read, "tag")->value), "new");
  EXPECT_EQ(std::get<double>(parameter(read, "twice")->value), 30.0);
}

TEST(DeckTemplate, ParametersTheDeckCannotTakeAreProblemsAtTheCasesLine) {
  const fs::path base = fresh("deck_checks");
  std::ofstream(base / "main.k") << "*KEYWORD\n*PARAMETER\nR vel     " "      10.0" "I n       " "         3\n*END\n";
  std::vector<batch::InputProblem> problems;
  const batch::DeckTemplate deck = batch::DeckTemplate::read(base / "main.k", problems);
  batch::CaseDefinition c;
  c.parameters = {{"speed", {1.0, 7}}, {"n", {2.5, 8}}, {"vel", {1.234567890123, 9}}};
  deck.check(c, "case[2]", base / "cases.toml", problems);
  ASSERT_EQ(problems.size(), 3U);
  std::map<int, std::string> by_line;
  for (const auto& p : problems) by_line[p.line] = p.to_string();
  EXPECT_NE(by_line[7].find("case[2].parameters.speed: the deck"), std::string::npos) << by_line[7];
  EXPECT_NE(by_line[7].find("defines no parameter 'speed'"), std::string::npos) << by_line[7];
  EXPECT_NE(by_line[8].find("must be an integer"), std::string::npos) << by_line[8];
  EXPECT_NE(by_line[9].find("needs 14 columns, the deck's field has 10"), std::string::npos) << by_line[9];
}
