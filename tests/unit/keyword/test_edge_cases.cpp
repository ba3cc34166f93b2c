// Inputs that once went wrong, each pinned with the answer it must give: blank part headings,
// two-card solids in long format, cards beyond a layout, eight-node shells, chained expressions,
// pipes, hostile nesting, include variants in flattened decks (and *INCLUDE_TRANSFORM followed), references wider than their field,
// extreme reals, out-of-range parameters, diff on thickness shells and split set lists, missing
// cards, suffixes after hints, underflow.

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

#include "../../support/deck_test_support.hpp"
#include "keyword/deck_diff.hpp"
#include "keyword/fortran_number.hpp"
#include "keyword/reader.hpp"
#include "keyword/writer.hpp"

namespace {

using namespace keyword;
using namespace keyword::testing;
namespace fs = std::filesystem;

const std::string kName = "/tmp/edge.k";


Deck read(const std::string& text, Diagnostics& d, const std::string& name = kName) { return read_deck_text(text, name, d); }


// Canonical text read back must be the same deck.
void expect_round_trip(const Deck& deck, const std::string& name = kName) {
  Diagnostics d;
  const std::string text = write_deck(deck);
  const Deck again = read_deck_text(text, name, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d) << text;
  const DiffResult diff = diff_decks(deck, again);
  EXPECT_TRUE(diff.equal()) << (diff.differences.empty() ? "" : diff.differences[0].where + ": " + diff.differences[0].what)
                            << "\n" << text;
}


}  // namespace

TEST(EdgeCases, BlankPartHeadingIsAHeadingCard) {
  Diagnostics d;
  const Deck deck = read("*PART\n\n" + padl("1", 10) + padl("1", 10) + padl("1", 10) + "\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const auto parts = deck.find("PART");
  ASSERT_EQ(parts.front()->cards.size(), 2u);
  EXPECT_EQ(parts.front()->cards[1].integer("pid"), 1);
  expect_round_trip(deck);
}

TEST(EdgeCases, PartHeadingWithoutItsDataCardIsAnError) {
  Diagnostics d;
  read("*PART\nlonely heading\n*END\n", d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].field, "pid");
}

TEST(EdgeCases, MissingTrailingCardIsAWarning) {
  Diagnostics d;
  read("*SECTION_SHELL\n" + padl("1", 10) + padl("2", 10) + "\n", d);
  EXPECT_EQ(d.n_errors(), 0u);
  ASSERT_EQ(d.n_warnings(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].field, "t1");
}

TEST(EdgeCases, TwoCardSolidsInLongFormat) {
  Diagnostics d;
  std::string nodes;
  for (int k = 1; k <= 8; ++k) nodes += padl(std::to_string(k), 20);
  const Deck deck = read("*ELEMENT_SOLID +\n" + padl("7", 20) + padl("3", 20) + "\n" + nodes + "\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().solids.size(), 1u);
  EXPECT_EQ(deck.mesh().solids.id[0], 7);
  EXPECT_EQ(deck.mesh().solids.part[0], 3);
  EXPECT_EQ(deck.mesh().solids.nodes[7], 8);
}

TEST(EdgeCases, TwoCardSolidWithBlankIdIsAnError) {
  Diagnostics d;
  read("*ELEMENT_SOLID (ten nodes format)\n" + padl("", 8) + padl("1", 8) + "\n" + padl("1", 8) + "\n", d);
  ASSERT_GE(d.n_errors(), 1u);
  EXPECT_EQ(d.all()[0].field, "eid");
}

TEST(EdgeCases, SuffixAfterAHint) {
  Diagnostics d;
  std::string nodes;
  for (int k = 1; k <= 8; ++k) nodes += padl(std::to_string(k), 10);
  const Deck deck = read("*ELEMENT_SOLID (ten nodes format) %\n" + padl("5", 10) + padl("2", 10) + "\n" + nodes + "\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().solids.size(), 1u);
  EXPECT_EQ(deck.mesh().solids.id[0], 5);
  EXPECT_EQ(deck.blocks()[0].format, CardFormat::i10);
}

TEST(EdgeCases, CardsBeyondTheLayoutAreKept) {
  Diagnostics d;
  const Deck deck = read("*CONTROL_TERMINATION\n       1.0\n       2.0\n", d);
  EXPECT_EQ(d.n_warnings(), 1u);
  EXPECT_NE(write_deck(deck).find("       2.0"), std::string::npos);
}

TEST(EdgeCases, EightNodeShellsKeepAllTheirNodes) {
  Diagnostics d;
  std::string row = padl("1", 8) + padl("1", 8);
  for (int k = 1; k <= 8; ++k) row += padl(std::to_string(k), 8);
  const Deck deck = read("*ELEMENT_SHELL\n" + row + "\n", d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_NE(write_deck(deck).find(row), std::string::npos);
}

TEST(EdgeCases, ExpressionsSeeEarlierLinesOfTheirBlock) {
  Diagnostics d;
  const Deck deck = read("*PARAMETER_EXPRESSION\nR a       2.0\nR b       a*2\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(std::get<double>(deck.parameters().all().back().value), 4.0);
}

TEST(EdgeCases, DeepNestingIsAnErrorNotACrash) {
  Diagnostics d;
  const std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
  read("*PARAMETER_EXPRESSION\nR a       " + deep + "\n", d);
  ASSERT_EQ(d.n_errors(), 1u);
  EXPECT_NE(d.all()[0].message.find("nests deeper"), std::string::npos);
  Diagnostics d2;
  read("*PARAMETER_EXPRESSION\nR a       " + std::string(100000, '-') + "1\n", d2);
  EXPECT_EQ(d2.n_errors(), 1u);
}

TEST(EdgeCases, ReadsFromAPipe) {
  TempDir dir;
  const fs::path fifo = dir.path() / "deck.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo) << "*NODE\n" << padl("1", 8) << padl("2.5", 16) << "\n"; });
  Diagnostics d;
  const Deck deck = read_deck(fifo.string(), d);
  writer.join();
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().nodes.size(), 1u);
  EXPECT_EQ(deck.mesh().nodes.xyz[0], 2.5);
}

TEST(EdgeCases, FlattenKeepsIncludeVariantsItDoesNotFollow) {
  Diagnostics d;
  const Deck deck = read("*KEYWORD\n*INCLUDE_BINARY\nother.bin\n*END\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  WriteOptions flat;
  flat.flatten = true;
  EXPECT_NE(write_deck(deck, flat).find("*INCLUDE_BINARY\nother.bin\n"), std::string::npos);
}

// *INCLUDE_TRANSFORM is followed (test_include_transform.cpp): a missing file is an error.
TEST(EdgeCases, IncludeTransformIsFollowed) {
  Diagnostics d;
  read("*KEYWORD\n*INCLUDE_TRANSFORM\nother.k\n         0         0         0         0         0         0\n*END\n", d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].where.line, 3);
  EXPECT_EQ(d.all()[0].keyword, "*INCLUDE_TRANSFORM");
  EXPECT_NE(d.all()[0].message.find("file not found"), std::string::npos);
}

TEST(EdgeCases, FlattenKeepsTheFormatOfALongInclude) {
  TempDir dir;
  dir.write("long.k", "*CONTROL_ENERGY\n" + padl("2", 20) + padl("2", 20) + "\n");
  dir.write("main.k", "*KEYWORD\n*INCLUDE +\nlong.k\n*END\n");
  Diagnostics d;
  const Deck deck = read_deck((dir.path() / "main.k").string(), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  WriteOptions flat;
  flat.flatten = true;
  EXPECT_NE(write_deck(deck, flat).find("*CONTROL_ENERGY +\n"), std::string::npos) << write_deck(deck, flat);
}

TEST(EdgeCases, ReferenceWiderThanItsFieldStillReadsBack) {
  Diagnostics d;
  const Deck deck = read("*PARAMETER\nRthickness       1.5\n*SECTION_SHELL\n1,2,,,,,,\n-&thickness,2.0,3.0,4.0\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  expect_round_trip(deck);
}

TEST(EdgeCases, ExtremeRealsFitTheirField) {
  EXPECT_EQ(format_real(1234567890123456.0, 16), "1234567890123456");
  const std::string big = format_real(-DBL_MAX, 10);
  double back = 0.0;
  ASSERT_LE(big.size(), 10u) << big;
  ASSERT_TRUE(parse_real(big, back)) << big;
  EXPECT_TRUE(std::isfinite(back));
  EXPECT_NEAR(back / -DBL_MAX, 1.0, 1e-3);  // four digits fit: "-1.797e308"
}

TEST(EdgeCases, UnderflowReadsAsZero) {
  double v = 1.0;
  ASSERT_TRUE(parse_real("1e-400", v));
  EXPECT_EQ(v, 0.0);
}

TEST(EdgeCases, HugeParameterInAnIntegerFieldIsAnError) {
  Diagnostics d;
  read("*PARAMETER\nR big     1.0e30\n*PART\np\n      &big         1         1\n", d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].field, "pid");
}

TEST(EdgeCases, DiffSeesThicknessShellChanges) {
  const std::string row = padl("1", 8) + padl("1", 8) + padl("1", 8) + padl("2", 8) + padl("3", 8) + padl("4", 8) + "\n";
  auto deck_with_beta = [&](const char* beta) {
    Diagnostics d;
    return read("*ELEMENT_SHELL_THICKNESS\n" + row + padl("1.", 16) + padl("1.", 16) + padl("1.", 16) + padl("1.", 16) +
                    padl(beta, 16) + "\n",
                d);
  };
  const DiffResult diff = diff_decks(deck_with_beta("30.0"), deck_with_beta("45.0"));
  ASSERT_EQ(diff.n_differences, 1u);
  EXPECT_NE(diff.differences[0].what.find("beta"), std::string::npos);
}

TEST(EdgeCases, DiffReadsBlanksAndSplitListsAsTheSolverDoes) {
  Diagnostics d;
  const Deck a = read("*PART\np\n         1         1         1\n*SET_NODE_LIST\n         5\n"
                      "         1         2         3         4         5         6         7         8\n",
                      d);
  const Deck b = read("*PART\np\n         1         1         1         0         0         0         0\n*SET_NODE_LIST\n"
                      "         5\n         1         2         3         4\n         5         6         7         8\n",
                      d);
  const DiffResult diff = diff_decks(a, b);
  EXPECT_TRUE(diff.equal()) << diff.differences[0].where << ": " << diff.differences[0].what;
}

TEST(EdgeCases, WritingKeepsTheTargetsPermissions) {
  TempDir dir;
  const fs::path target = dir.path() / "out.k";
  std::ofstream(target) << "old\n";
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  Diagnostics d;
  write_deck_file(read("*KEYWORD\n*END\n", d), target.string());
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}
