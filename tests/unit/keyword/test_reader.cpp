// Format rules as the reader applies them (read_deck_text / read_deck): layouts and widths, line
// endings, comments, opaque blocks, options, parameters, includes and error reporting.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "../../support/deck_test_support.hpp"
#include "keyword/reader.hpp"

namespace {

using namespace keyword;
using namespace keyword::testing;
namespace fs = std::filesystem;

const std::string kName = "/tmp/x.k";


// A *NODE row in the small format (I8, 3E16, 2I8); `w` widens it: {8,16} small, {10,16} I10, {20,20} long.
std::string node_row(const std::string& id, const std::string& x, const std::string& y, const std::string& z,
                     int wi = 8, int wr = 16) {
  return padl(id, wi) + padl(x, wr) + padl(y, wr) + padl(z, wr);
}

// An element row (I8 each).
std::string element_row(const std::vector<std::string>& fields) {
  std::string s;
  for (const auto& f : fields) s += padl(f, 8);
  return s;
}

// The errors among the diagnostics, in the order reported (warnings left out).
std::vector<Diagnostic> errors_of(const Diagnostics& d) {
  std::vector<Diagnostic> out;
  for (const auto& x : d.all())
    if (x.severity == Severity::error) out.push_back(x);
  return out;
}



const KeywordBlock* only_block(const Deck& deck, const std::string& name) {
  const auto found = deck.find(name);
  EXPECT_EQ(found.size(), 1u) << "blocks named " << name;
  return found.empty() ? nullptr : found.front();
}

// --- layouts and widths -----------------------------------------------------------------------

TEST(Reader, NodeFixedRows) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n*NODE\n" + node_row("1", "0.0", "1.0", "2.0") + padl("1", 8) + padl("7", 8) +
                           "\n" + node_row("2", "1.5", "-2.5", "3.e-3") + "\n" + node_row("30", ".5", "7.85-9", "1.0D2") +
                           "\n*END\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const NodeArrays& n = deck.mesh().nodes;
  ASSERT_EQ(n.size(), 3u);
  EXPECT_EQ(n.id, (std::vector<std::int64_t>{1, 2, 30}));
  EXPECT_EQ(n.xyz, (std::vector<double>{0.0, 1.0, 2.0, 1.5, -2.5, 3e-3, 0.5, 7.85e-9, 100.0}));
  EXPECT_EQ(n.tc, (std::vector<std::int8_t>{1, 0, 0}));  // blank constraint codes are 0
  EXPECT_EQ(n.rc, (std::vector<std::int8_t>{7, 0, 0}));
  const KeywordBlock* b = only_block(deck, "NODE");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->table, MeshTable::nodes);
  EXPECT_EQ(b->table_first, 0u);
  EXPECT_EQ(b->table_count, 3u);
  EXPECT_EQ(b->line, 2);
}

TEST(Reader, NodeI10Suffix) {
  Diagnostics d;
  const std::string text = "*NODE %\n" + node_row("1234567890", "1.5", "2.5", "3.5", 10, 16) + padl("3", 10) +
                           padl("4", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().nodes.size(), 1u);
  EXPECT_EQ(deck.mesh().nodes.id[0], 1234567890);
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1.5, 2.5, 3.5}));
  EXPECT_EQ(deck.mesh().nodes.tc[0], 3);
  EXPECT_EQ(deck.mesh().nodes.rc[0], 4);
  EXPECT_EQ(deck.blocks()[0].format, CardFormat::i10);
  EXPECT_TRUE(deck.blocks()[0].format_suffix);
}

TEST(Reader, NodeLongSuffix) {
  // Long format widens every field to at least 20: I20, 3E20, 2I20.
  Diagnostics d;
  const std::string text = "*NODE +\n" + node_row("123456789012345", "1.2345678901234567", "-0.1", "1e-300", 20, 20) +
                           padl("2", 20) + padl("5", 20) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().nodes.size(), 1u);
  EXPECT_EQ(deck.mesh().nodes.id[0], 123456789012345);
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1.2345678901234567, -0.1, 1e-300}));
  EXPECT_EQ(deck.mesh().nodes.tc[0], 2);
  EXPECT_EQ(deck.mesh().nodes.rc[0], 5);
  EXPECT_EQ(deck.blocks()[0].format, CardFormat::long_format);
}

TEST(Reader, KeywordLongYSetsTheFileFormat) {
  Diagnostics d;
  const std::string text = "*KEYWORD LONG=Y\n*NODE\n" + node_row("10000000001", "1.25", "2.", "3.", 20, 20) +
                           "\n*NODE -\n" + node_row("5", "4.", "5.", "6.") + "\n*END\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.files()[0].format, CardFormat::long_format);
  const auto nodes = deck.find("NODE");
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes[0]->format, CardFormat::long_format);
  EXPECT_EQ(nodes[1]->format, CardFormat::standard);  // '-' selects the small format in a long deck
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{10000000001, 5}));
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1.25, 2, 3, 4, 5, 6}));
}

TEST(Reader, KeywordI10Y) {
  Diagnostics d;
  const std::string text = "*KEYWORD I10=Y\n*ELEMENT_SHELL\n" + padl("1000000001", 10) + padl("2", 10) + padl("11", 10) +
                           padl("12", 10) + padl("13", 10) + padl("14", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.files()[0].format, CardFormat::i10);
  ASSERT_EQ(deck.mesh().shells.size(), 1u);
  EXPECT_EQ(deck.mesh().shells.id[0], 1000000001);
  EXPECT_EQ(deck.mesh().shells.nodes, (std::vector<std::int64_t>{11, 12, 13, 14}));
}

TEST(Reader, FreeFormatNodeRows) {
  Diagnostics d;
  const Deck deck = read_deck_text("*NODE\n3, 1.0, 2.0, 3.0\n4,,-1.5e1,,1,2\n" + node_row("5", "7.", "8.", "9.") + "\n",
                                   kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{3, 4, 5}));
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1, 2, 3, 0, -15, 0, 7, 8, 9}));  // blanks: default 0
  EXPECT_EQ(deck.mesh().nodes.tc, (std::vector<std::int8_t>{0, 1, 0}));
  EXPECT_EQ(deck.mesh().nodes.rc, (std::vector<std::int8_t>{0, 2, 0}));
}

TEST(Reader, TextPastColumn80IsIgnored) {
  // Columns beyond 80 are ignored, even when they hold a comma (which must not turn the card into
  // a free-format one).
  Diagnostics d;
  const std::string card = padr(padl("0.01", 10) + padl("100", 10), 80);
  const Deck deck = read_deck_text("*CONTROL_TERMINATION\n" + card + "end time, cycles\n", kName, d);
  const KeywordBlock* b = only_block(deck, "CONTROL_TERMINATION");
  ASSERT_NE(b, nullptr);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(b->cards.size(), 1u);
  EXPECT_EQ(b->cards[0].real("endtim"), 0.01);
  EXPECT_EQ(b->cards[0].integer("endcyc"), 100);

  // The same in a mesh table row.
  Diagnostics d2;
  const Deck nodes = read_deck_text("*NODE\n" + padr(node_row("1", "1.5", "2.5", "3.5"), 80) + "x, y, z\n", kName, d2);
  ASSERT_FALSE(d2.has_errors()) << all_messages(d2);
  EXPECT_EQ(nodes.mesh().nodes.xyz, (std::vector<double>{1.5, 2.5, 3.5}));
}

TEST(Reader, TextPastTheCardWithoutCommaIsIgnored) {
  Diagnostics d;
  const Deck deck = read_deck_text("*CONTROL_TERMINATION\n" + padl("0.01", 10) + padl("100", 10) +
                                       padl("", 40) + "    trailing notes\n",
                                   kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* b = only_block(deck, "CONTROL_TERMINATION");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->cards[0].real("endtim"), 0.01);
  EXPECT_EQ(b->cards[0].integer("endcyc"), 100);
}

// --- lines, case, blanks ----------------------------------------------------------------------

TEST(Reader, CrlfLineEndings) {
  Diagnostics d;
  const std::string text = "*KEYWORD\r\n*NODE\r\n" + node_row("1", "1.5", "2.5", "3.5") + "\r\n*PART\r\nhood\r\n" +
                           padl("1", 10) + padl("2", 10) + padl("3", 10) + "\r\n*END\r\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1.5, 2.5, 3.5}));
  const KeywordBlock* part = only_block(deck, "PART");
  ASSERT_NE(part, nullptr);
  EXPECT_EQ(part->header, "*PART");  // CR stripped
  EXPECT_EQ(part->cards[0].text("heading"), "hood");
  EXPECT_EQ(part->cards[1].integer("mid"), 3);
  for (const auto& b : deck.blocks())
    for (const auto& l : b.lines) EXPECT_EQ(l.text.find('\r'), std::string_view::npos);
}

TEST(Reader, MissingFinalNewline) {
  Diagnostics d;
  const Deck deck = read_deck_text("*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n" + node_row("2", "4.", "5.", "6."),
                                   kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(deck.mesh().nodes.xyz[5], 6.0);
  EXPECT_FALSE(deck.files()[0].has_final_newline);

  Diagnostics d2;
  const Deck with_newline = read_deck_text("*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n", kName, d2);
  EXPECT_TRUE(with_newline.files()[0].has_final_newline);
}

TEST(Reader, Utf8ByteOrderMark) {
  Diagnostics d;
  const Deck deck = read_deck_text("\xEF\xBB\xBF*KEYWORD\n*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n", kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_GE(deck.blocks().size(), 2u);
  EXPECT_EQ(deck.blocks()[0].name, "KEYWORD");
  EXPECT_EQ(deck.blocks()[0].header, "*KEYWORD");
  EXPECT_EQ(deck.mesh().nodes.size(), 1u);
}

TEST(Reader, LowerCaseKeywordNames) {
  Diagnostics d;
  const std::string text = "*keyword\n*node\n" + node_row("1", "1.", "2.", "3.") + "\n*Section_Shell_Title\nsec\n" +
                           padl("4", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.blocks().size(), 3u);
  EXPECT_EQ(deck.blocks()[1].name, "NODE");
  EXPECT_EQ(deck.blocks()[1].header, "*node");  // the header is kept as written
  EXPECT_EQ(deck.mesh().nodes.size(), 1u);
  EXPECT_EQ(deck.blocks()[2].name, "SECTION_SHELL_TITLE");
  ASSERT_TRUE(deck.blocks()[2].known());
  EXPECT_EQ(deck.blocks()[2].cards[1].integer("secid"), 4);
  EXPECT_EQ(keyword_name("*section_shell_title +"), "SECTION_SHELL_TITLE");
  EXPECT_EQ(keyword_name("  *node %"), "NODE");
  EXPECT_EQ(keyword_name("*ELEMENT_SOLID (ten nodes format)"), "ELEMENT_SOLID");
}

TEST(Reader, LeadingBlanksBeforeStar) {
  Diagnostics d;
  const Deck deck = read_deck_text("   *KEYWORD\n \t*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n  *END\n", kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.blocks().size(), 3u);
  EXPECT_EQ(deck.blocks()[0].name, "KEYWORD");
  EXPECT_EQ(deck.blocks()[1].name, "NODE");
  EXPECT_EQ(deck.blocks()[2].name, "END");
  EXPECT_EQ(deck.mesh().nodes.size(), 1u);
}

// --- comments and opaque blocks ---------------------------------------------------------------

TEST(Reader, CommentsAttachToTheirBlock) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n"                 // 1
                           "$ nodes of the hood\n"      // 2
                           "  $ indented comment\n"     // 3
                           "*NODE\n"                    // 4
                           "$#   nid               x\n"  // 5
                           + node_row("1", "1.", "2.", "3.") + "\n"  // 6
                           "$ between rows\n"           // 7
                           + node_row("2", "4.", "5.", "6.") + "\n"  // 8
                           "$ before end\n"             // 9
                           "*END\n";                    // 10
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* node = only_block(deck, "NODE");
  ASSERT_NE(node, nullptr);
  ASSERT_EQ(node->preamble.size(), 2u);
  EXPECT_EQ(node->preamble[0].text, "$ nodes of the hood");
  EXPECT_EQ(node->preamble[0].number, 2);
  EXPECT_EQ(node->preamble[0].kind, LineKind::comment);
  EXPECT_EQ(node->preamble[1].text, "  $ indented comment");
  ASSERT_EQ(node->lines.size(), 4u);
  EXPECT_EQ(node->lines[0].kind, LineKind::comment);
  EXPECT_EQ(node->lines[0].number, 5);
  EXPECT_EQ(node->lines[1].kind, LineKind::card);
  EXPECT_EQ(node->lines[2].text, "$ between rows");
  EXPECT_EQ(node->lines[2].kind, LineKind::comment);
  EXPECT_EQ(node->lines[3].kind, LineKind::card);
  // A comment after the last card belongs to the keyword that follows.
  const KeywordBlock* end = only_block(deck, "END");
  ASSERT_NE(end, nullptr);
  ASSERT_EQ(end->preamble.size(), 1u);
  EXPECT_EQ(end->preamble[0].text, "$ before end");
  EXPECT_EQ(deck.mesh().nodes.size(), 2u);
}

TEST(Reader, CommentBlockIsVerbatim) {
  Diagnostics d;
  const std::string text = "*COMMENT free text on the header\n"
                           "Anything, even &undefined or 1.5.5, goes here  \n"
                           "\tsecond line\n"
                           "*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  EXPECT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* c = only_block(deck, "COMMENT");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->verbatim);
  EXPECT_EQ(c->header, "*COMMENT free text on the header");
  ASSERT_EQ(c->lines.size(), 2u);
  EXPECT_EQ(c->lines[0].text, "Anything, even &undefined or 1.5.5, goes here  ");
  EXPECT_EQ(c->lines[1].text, "\tsecond line");
  EXPECT_EQ(deck.mesh().nodes.size(), 1u);
}

TEST(Reader, EndStopsReading) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n*END\n*NODE\n" +
                           node_row("2", "1.", "2.", "3.") + "\n*NOT_READ\ngarbage &x\n";
  const Deck deck = read_deck_text(text, kName, d);
  EXPECT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.blocks().size(), 3u);
  EXPECT_EQ(deck.blocks().back().name, "END");
  EXPECT_TRUE(deck.find("NOT_READ").empty());
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{1}));
}

TEST(Reader, PgpMessageIsOneVerbatimBlock) {
  Diagnostics d;
  const std::vector<std::string> inside = {"Version: GnuPG v2", "", "hQEMA5vN0lGfW2ZBAQf+K3x,&notaparam", "*NOT_A_KEYWORD",
                                           "$ not a comment", "=AbCd"};
  std::string text = "*KEYWORD\n-----BEGIN PGP MESSAGE-----\n";
  for (const auto& l : inside) text += l + "\n";
  text += "-----END PGP MESSAGE-----\n*NODE\n" + node_row("1", "1.", "2.", "3.") + "\n*END\n";
  const Deck deck = read_deck_text(text, kName, d);
  EXPECT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.blocks().size(), 4u);  // KEYWORD, the message, NODE, END
  const KeywordBlock& pgp = deck.blocks()[1];
  EXPECT_TRUE(pgp.verbatim);
  EXPECT_FALSE(pgp.known());
  EXPECT_EQ(pgp.header, "-----BEGIN PGP MESSAGE-----");
  ASSERT_EQ(pgp.lines.size(), inside.size() + 1);
  for (std::size_t i = 0; i < inside.size(); ++i) EXPECT_EQ(pgp.lines[i].text, inside[i]);
  EXPECT_EQ(pgp.lines.back().text, "-----END PGP MESSAGE-----");
  EXPECT_TRUE(deck.find("NOT_A_KEYWORD").empty());
  EXPECT_EQ(deck.blocks()[2].name, "NODE");
  EXPECT_EQ(deck.mesh().nodes.size(), 1u);
}

TEST(Reader, UnknownKeywordKeptVerbatim) {
  Diagnostics d;
  const std::vector<std::string> lines = {"  1, 2.5,, x  ", "\t tabbed   ", "", "12345678901234567890123456789012345678901234567890"
                                          "1234567890123456789012345678901234567890 past 80"};
  std::string text = "*DEFINE_SOMETHING_NEW_ID  hint text \n";
  for (const auto& l : lines) text += l + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  EXPECT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.blocks().size(), 1u);
  const KeywordBlock& b = deck.blocks()[0];
  EXPECT_EQ(b.name, "DEFINE_SOMETHING_NEW_ID");
  EXPECT_TRUE(b.verbatim);
  EXPECT_FALSE(b.known());
  EXPECT_TRUE(b.cards.empty());
  EXPECT_EQ(b.header, "*DEFINE_SOMETHING_NEW_ID  hint text ");
  ASSERT_EQ(b.lines.size(), lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(b.lines[i].text, lines[i]);
}

// --- known keywords ---------------------------------------------------------------------------

TEST(Reader, PartHeadingAndDataPairsRepeat) {
  Diagnostics d;
  const std::string text = "*PART\nfirst part\n" + padl("1", 10) + padl("2", 10) + padl("3", 10) +
                           "\nsecond part, with a comma\n11,12,13,,5\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* b = only_block(deck, "PART");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->cards.size(), 4u);
  EXPECT_EQ(b->cards[0].text("heading"), "first part");
  EXPECT_EQ(b->cards[1].integer("pid"), 1);
  EXPECT_EQ(b->cards[1].integer("secid"), 2);
  EXPECT_EQ(b->cards[1].integer("mid"), 3);
  EXPECT_FALSE(b->cards[1].has("eosid"));
  EXPECT_EQ(b->cards[1].integer("eosid"), 0);
  EXPECT_EQ(b->cards[2].text("heading"), "second part, with a comma");  // a heading is never free format
  EXPECT_EQ(b->cards[3].integer("pid"), 11);
  EXPECT_EQ(b->cards[3].integer("mid"), 13);
  EXPECT_EQ(b->cards[3].integer("hgid"), 5);
  EXPECT_EQ(b->cards[3].line(), 5);
}

TEST(Reader, SectionShellTitleResolvesOption) {
  Diagnostics d;
  const std::string text = "*SECTION_SHELL_TITLE\nDoor inner, 1.2 mm\n" + padl("7", 10) + padl("16", 10) +
                           padl("0.8333", 10) + padl("3", 10) + "\n" + padl("1.2", 10) + padl("1.2", 10) +
                           padl("1.1", 10) + padl("1.1", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* b = only_block(deck, "SECTION_SHELL_TITLE");
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(b->known());
  EXPECT_EQ(b->resolved.schema->name, "SECTION_SHELL");
  ASSERT_EQ(b->resolved.options.size(), 1u);
  EXPECT_EQ(b->resolved.options[0]->token, "TITLE");
  ASSERT_EQ(b->cards.size(), 3u);
  EXPECT_EQ(b->cards[0].text("title"), "Door inner, 1.2 mm");  // the title card comes first
  EXPECT_EQ(b->cards[1].integer("secid"), 7);
  EXPECT_EQ(b->cards[1].integer("elform"), 16);
  EXPECT_EQ(b->cards[1].real("shrf"), 0.8333);
  EXPECT_EQ(b->cards[1].integer("nip"), 3);
  EXPECT_EQ(b->cards[1].integer("propt"), 1);  // schema default
  EXPECT_EQ(b->cards[2].real("t1"), 1.2);
  EXPECT_EQ(b->cards[2].real("t4"), 1.1);
  EXPECT_EQ(deck.find_schema("SECTION_SHELL").size(), 1u);
}

TEST(Reader, BlankLineIsACardOfDefaults) {
  Diagnostics d;
  const std::string text = "*CONTROL_TIMESTEP\n\n" + padl("-1.0e-4", 10) + padl("12", 10) + "\n*CONTROL_TERMINATION\n" +
                           padl("0.5", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* b = only_block(deck, "CONTROL_TIMESTEP");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->cards.size(), 2u);
  EXPECT_FALSE(b->cards[0].has("dtinit"));
  EXPECT_EQ(b->cards[0].real("tssfac"), 0.9);  // the blank first card takes all defaults
  EXPECT_EQ(b->cards[0].line(), 2);
  ASSERT_GE(b->cards[1].schema().field_index("dt2msf"), 0);  // the second line is card 2, not card 1
  EXPECT_EQ(b->cards[1].real("dt2msf"), -1.0e-4);
  EXPECT_EQ(b->cards[1].integer("dt2mslc"), 12);
}

TEST(Reader, ShellTriangleRepeatsN3) {
  Diagnostics d;
  const std::string text = "*ELEMENT_SHELL\n" + element_row({"1", "5", "1", "2", "3", "4"}) + "\n" +
                           element_row({"2", "5", "2", "3", "4"}) + "\n" + "3,6,7,8,9\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const ElementArrays& s = deck.mesh().shells;
  EXPECT_EQ(s.nodes_per_element, 4);
  EXPECT_EQ(s.id, (std::vector<std::int64_t>{1, 2, 3}));
  EXPECT_EQ(s.part, (std::vector<std::int64_t>{5, 5, 6}));
  EXPECT_EQ(s.nodes, (std::vector<std::int64_t>{1, 2, 3, 4, 2, 3, 4, 4, 7, 8, 9, 9}));  // blank n4 = n3
  EXPECT_TRUE(s.thickness.empty());
}

TEST(Reader, SolidElementsOneCardLayout) {
  Diagnostics d;
  const std::string text = "*ELEMENT_SOLID\n" + element_row({"1", "2", "1", "2", "3", "4", "5", "6", "7", "8"}) + "\n" +
                           element_row({"2", "2", "1", "2", "3", "4", "4", "4", "4", "4"}) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const ElementArrays& s = deck.mesh().solids;
  EXPECT_EQ(s.nodes_per_element, 8);
  EXPECT_EQ(s.id, (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(s.part, (std::vector<std::int64_t>{2, 2}));
  EXPECT_EQ(s.nodes, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8, 1, 2, 3, 4, 4, 4, 4, 4}));
}

TEST(Reader, SolidElementsTwoCardLayout) {
  Diagnostics d;
  const std::string text = "*ELEMENT_SOLID (ten nodes format)\n" + element_row({"9", "3"}) + "\n" +
                           element_row({"11", "12", "13", "14", "15", "16", "17", "18", "19", "20"}) + "\n" +
                           "*ELEMENT_SOLID\n" + element_row({"10", "4"}) + "\n" +  // detected: first row is short
                           element_row({"21", "22", "23", "24", "25", "26", "27", "28"}) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const ElementArrays& s = deck.mesh().solids;
  EXPECT_EQ(s.id, (std::vector<std::int64_t>{9, 10}));
  EXPECT_EQ(s.part, (std::vector<std::int64_t>{3, 4}));
  EXPECT_EQ(s.nodes, (std::vector<std::int64_t>{11, 12, 13, 14, 15, 16, 17, 18, 21, 22, 23, 24, 25, 26, 27, 28}));
}

TEST(Reader, MultipleErrorsAreAllReported) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n"                                            // 1
                           "*NODE\n"                                               // 2
                           + node_row("1", "abc", "0.", "0.") + "\n"               // 3
                           + node_row("2", "1.0", "2.0", "xyz") + "\n"             // 4
                           "*SECTION_SHELL\n"                                      // 5
                           + padl("1", 10) + "       bad\n"                        // 6
                           "*PART\n"                                               // 7
                           "heading\n"                                             // 8
                           "       1.5\n"                                          // 9
                           "*END\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_EQ(d.n_errors(), 4u) << all_messages(d);
  const auto all = errors_of(d);
  EXPECT_EQ(all[0].where.line, 3);
  EXPECT_EQ(all[0].where.column, 22);  // x is columns 9-24, "abc" right-aligned
  EXPECT_EQ(all[0].field, "x");
  EXPECT_EQ(all[0].keyword, "*NODE");
  EXPECT_EQ(all[1].where.line, 4);
  EXPECT_EQ(all[1].where.column, 54);
  EXPECT_EQ(all[1].field, "z");
  EXPECT_EQ(all[2].where.line, 6);
  EXPECT_EQ(all[2].where.column, 18);
  EXPECT_EQ(all[2].field, "elform");
  EXPECT_EQ(all[2].keyword, "*SECTION_SHELL");
  EXPECT_EQ(all[3].where.line, 9);
  EXPECT_EQ(all[3].field, "pid");
  EXPECT_EQ(all[3].message, "not an integer");
  for (const auto& x : all) EXPECT_EQ(x.where.file, kName);
  EXPECT_EQ(deck.mesh().nodes.size(), 0u);  // both rows were bad
}

// --- parameters -------------------------------------------------------------------------------

TEST(Reader, ParametersOfEachTypeAreSubstituted) {
  Diagnostics d;
  const std::string text =
      "*KEYWORD\n*PARAMETER\n" + padr("R thick", 10) + padl("1.5", 10) + padr("I nip", 10) + padl("3", 10) +
      padr("Cmat", 10) + padl("steel", 10) + "\n"
      "*SECTION_SHELL\n" + padl("1", 10) + padl("2", 10) + padl("", 10) + padl("&nip", 10) + "\n" +
      padl("&thick", 10) + padl("-&thick", 10) + padl("&NIP", 10) + "\n"
      "*PART\n&mat\n" + padl("1", 10) + padl("1", 10) + padl("-&nip", 10) + "\n"
      "*NODE\n" + node_row("1", "&thick", "-&thick", "0.") + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const auto& params = deck.parameters().all();
  ASSERT_EQ(params.size(), 3u);
  EXPECT_EQ(params[0].type, ParameterType::real);
  EXPECT_EQ(std::get<double>(params[0].value), 1.5);
  EXPECT_EQ(params[1].type, ParameterType::integer);
  EXPECT_EQ(std::get<std::int64_t>(params[1].value), 3);
  EXPECT_EQ(params[2].type, ParameterType::text);
  EXPECT_EQ(params[2].name, "mat");
  EXPECT_EQ(std::get<std::string>(params[2].value), "steel");

  const KeywordBlock* s = only_block(deck, "SECTION_SHELL");
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(s->uses_parameters);
  EXPECT_EQ(s->cards[0].integer("nip"), 3);
  EXPECT_EQ(s->cards[1].real("t1"), 1.5);
  EXPECT_EQ(s->cards[1].real("t2"), -1.5);
  EXPECT_EQ(s->cards[1].real("t3"), 3.0);  // an integer parameter in a real field
  ASSERT_EQ(s->cards[1].references().size(), 3u);
  EXPECT_EQ(s->cards[1].references()[1], (std::pair<int, std::string>{1, "-&thick"}));
  const KeywordBlock* p = only_block(deck, "PART");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->cards[0].text("heading"), "steel");
  EXPECT_EQ(p->cards[1].integer("mid"), -3);
  EXPECT_EQ(deck.mesh().nodes.xyz, (std::vector<double>{1.5, -1.5, 0.0}));
}

TEST(Reader, UndefinedParameterErrorLocation) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n*SECTION_SHELL\n" + padl("1", 10) + padl("2", 10) + padl("1.0", 10) +
                           padl("&nope", 10) + "\n*NODE\n" + node_row("1", "&undef", "0.", "0.") + "\n";
  read_deck_text(text, kName, d);
  ASSERT_EQ(d.n_errors(), 2u) << all_messages(d);
  const auto errors = errors_of(d);
  const Diagnostic& e = errors[0];
  EXPECT_EQ(e.where.line, 3);
  EXPECT_EQ(e.where.column, 36);  // nip is columns 31-40; "&nope" starts at 36
  EXPECT_EQ(e.field, "nip");
  EXPECT_EQ(e.keyword, "*SECTION_SHELL");
  EXPECT_EQ(e.message, "undefined parameter 'nope'");
  const Diagnostic& n = errors[1];
  EXPECT_EQ(n.where.line, 5);
  EXPECT_EQ(n.where.column, 19);
  EXPECT_EQ(n.field, "x");
}

TEST(Reader, ParameterUsedBeforeItsDefinitionIsUndefined) {
  Diagnostics d;
  const std::string text = "*SECTION_SHELL\n" + padl("&id", 10) + "\n*PARAMETER\n" + padr("I id", 10) + padl("5", 10) + "\n";
  read_deck_text(text, kName, d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].message, "undefined parameter 'id'");
  EXPECT_EQ(d.all()[0].where.line, 2);
}

TEST(Reader, ParameterExpression) {
  Diagnostics d;
  const std::string text = "*PARAMETER\n" + padr("R a", 10) + padl("2.0", 10) + "\n"
                           "*PARAMETER_EXPRESSION\n" +
                           padr("R b", 10) + "&a*3+1\n" +
                           padr("I c", 10) + "nint(2.6)\n" +
                           padr("R d", 10) + "max(1, a, 5)\n"
                           "R e,2*a\n"
                           "*SECTION_SHELL\n" + padl("1", 10) + "\n" + padl("&b", 10) + padl("&c", 10) + padl("&d", 10) +
                           padl("&e", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const ParameterScope all = deck.parameters().scope(0);
  ASSERT_NE(deck.parameters().find("c", all), nullptr);
  EXPECT_EQ(deck.parameters().find("c", all)->type, ParameterType::integer);
  EXPECT_EQ(std::get<std::int64_t>(deck.parameters().find("c", all)->value), 3);
  const KeywordBlock* s = only_block(deck, "SECTION_SHELL");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->cards[1].real("t1"), 7.0);
  EXPECT_EQ(s->cards[1].real("t2"), 3.0);
  EXPECT_EQ(s->cards[1].real("t3"), 5.0);
  EXPECT_EQ(s->cards[1].real("t4"), 4.0);  // free-format "R e,2*a"
}

TEST(Reader, ParameterExpressionErrorNamesTheExpression) {
  Diagnostics d;
  read_deck_text("*PARAMETER_EXPRESSION\n" + padr("R b", 10) + "&zz*2\n", kName, d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].where.line, 2);
  EXPECT_EQ(d.all()[0].where.column, 11);
  EXPECT_EQ(d.all()[0].field, "expression");
  EXPECT_EQ(d.all()[0].message, "undefined parameter 'zz'");
}

TEST(Reader, ParameterRedefinitionWarnsWithFirstDefinition) {
  Diagnostics d;
  const std::string text = "*KEYWORD\n*PARAMETER\n" + padr("R a", 10) + padl("1.0", 10) + "\n*PARAMETER\n" +
                           padr("R a", 10) + padl("2.0", 10) + "\n*SECTION_SHELL\n" + padl("1", 10) + "\n" +
                           padl("&a", 10) + "\n";
  const Deck deck = read_deck_text(text, kName, d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(d.n_warnings(), 1u) << all_messages(d);
  const KeywordBlock* s = only_block(deck, "SECTION_SHELL");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->cards[1].real("t1"), 2.0);  // the new value applies from the redefinition on
  const std::string& message = d.all()[0].message;
  EXPECT_NE(message.find("first defined at /tmp/x.k:3)"), std::string::npos) << message;
  EXPECT_EQ(d.all()[0].where.line, 5);
}

// --- includes ---------------------------------------------------------------------------------

TEST(Reader, IncludeRelativeToTheIncludingFile) {
  TempDir dir;
  const fs::path main = dir.write("main.k", "*KEYWORD\n*INCLUDE\nsub/inc.k\n*NODE\n" + node_row("1", "1.", "0.", "0.") +
                                                "\n*END\n");
  dir.write("sub/inc.k", "*KEYWORD\n*INCLUDE\npart.k\n*NODE\n" + node_row("2", "2.", "0.", "0.") + "\n*END\n");
  dir.write("sub/part.k", "*NODE\n" + node_row("3", "3.", "0.", "0.") + "\n");
  dir.write("part.k", "*NODE\n" + node_row("99", "99.", "0.", "0.") + "\n");  // must not be the one found
  Diagnostics d;
  const Deck deck = read_deck(main.string(), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{3, 2, 1}));  // reading order
  ASSERT_EQ(deck.files().size(), 3u);
  EXPECT_EQ(deck.files()[1].parent, 0);
  EXPECT_EQ(deck.files()[2].parent, 1);
  EXPECT_EQ(fs::path(deck.files()[2].path).filename(), "part.k");
  EXPECT_EQ(fs::path(deck.files()[2].path).parent_path().filename(), "sub");

  // The same from memory: includes resolve against the folder of the name given.
  Diagnostics d2;
  std::ifstream in(main);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Deck from_text = read_deck_text(text, main.string(), d2);
  ASSERT_FALSE(d2.has_errors()) << all_messages(d2);
  EXPECT_EQ(from_text.mesh().nodes.id, (std::vector<std::int64_t>{3, 2, 1}));
}

TEST(Reader, IncludeNameContinuedOverTwoLines) {
  TempDir dir;
  dir.write("a_rather_long_folder_name_for_the_include_files/nodes_of_the_model.k",
            "*NODE\n" + node_row("7", "1.", "2.", "3.") + "\n");
  const std::string text = "*KEYWORD\n*INCLUDE\na_rather_long_folder_name_for_the_include_files/ +\nnodes_of_the_model.k\n*END\n";
  Diagnostics d;
  const Deck deck = read_deck_text(text, (dir.path() / "main.k").string(), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{7}));
  EXPECT_EQ(deck.files().size(), 2u);
}

TEST(Reader, IncludePathFolders) {
  TempDir dir;
  dir.write("lib/materials.k", "*PART\nfrom lib\n" + padl("4", 10) + "\n");
  const std::string text = "*KEYWORD\n*INCLUDE_PATH\nlib\n*INCLUDE\nmaterials.k\n*END\n";
  Diagnostics d;
  const Deck deck = read_deck_text(text, (dir.path() / "main.k").string(), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const KeywordBlock* p = only_block(deck, "PART");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->cards[0].text("heading"), "from lib");
  EXPECT_EQ(p->cards[1].integer("pid"), 4);
  EXPECT_EQ(p->file, 1);
}

TEST(Reader, IncludeCycleIsAnError) {
  TempDir dir;
  const fs::path a = dir.write("a.k", "*KEYWORD\n*INCLUDE\nb.k\n*END\n");
  const fs::path b = dir.write("b.k", "*NODE\n" + node_row("5", "1.", "2.", "3.") + "\n*INCLUDE\na.k\n");
  Diagnostics d;
  const Deck deck = read_deck(a.string(), d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  const Diagnostic& e = d.all()[0];
  EXPECT_EQ(e.message.rfind("include cycle", 0), 0u) << e.message;
  EXPECT_EQ(e.keyword, "*INCLUDE");
  EXPECT_EQ(e.text, "a.k");
  EXPECT_EQ(e.where.file, b.lexically_normal().string());
  EXPECT_EQ(e.where.line, 4);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{5}));  // b.k was read once
}

TEST(Reader, MissingIncludeNamesTheFile) {
  TempDir dir;
  Diagnostics d;
  read_deck_text("*KEYWORD\n*INCLUDE\nno_such_file.k\n*END\n", (dir.path() / "main.k").string(), d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  const Diagnostic& e = d.all()[0];
  EXPECT_EQ(e.text, "no_such_file.k");
  EXPECT_EQ(e.field, "filename");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_NE(e.message.find("not found"), std::string::npos) << e.message;
  EXPECT_NE(to_string(e).find("no_such_file.k"), std::string::npos);
}

TEST(Reader, LocalParameterNotSeenBySiblingInclude) {
  TempDir dir;
  dir.write("a.k", "*PARAMETER_LOCAL\n" + padr("R p", 10) + padl("1.0", 10) + "\n*SECTION_SHELL\n" + padl("1", 10) +
                       "\n" + padl("&p", 10) + "\n");
  dir.write("b.k", "*SECTION_SHELL\n" + padl("2", 10) + "\n" + padl("&p", 10) + "\n");
  const fs::path main = dir.write("main.k", "*KEYWORD\n*INCLUDE\na.k\n*INCLUDE\nb.k\n*END\n");
  Diagnostics d;
  const Deck deck = read_deck(main.string(), d);
  ASSERT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_EQ(d.all()[0].message, "undefined parameter 'p'");
  EXPECT_EQ(fs::path(d.all()[0].where.file).filename(), "b.k");
  EXPECT_EQ(d.all()[0].where.line, 3);
  const auto sections = deck.find("SECTION_SHELL");
  ASSERT_EQ(sections.size(), 2u);
  EXPECT_EQ(sections[0]->cards[1].real("t1"), 1.0);
}

TEST(Reader, IncludeInheritsTheMainFileFormatUnlessSuffixed) {
  TempDir dir;
  dir.write("long.k", "*NODE\n" + node_row("100000000001", "1.5", "0.", "0.", 20, 20) + "\n");
  dir.write("small.k", "*NODE\n" + node_row("2", "2.5", "0.", "0.") + "\n");
  const fs::path main = dir.write("main.k", "*KEYWORD LONG=Y\n*INCLUDE\nlong.k\n*INCLUDE -\nsmall.k\n*END\n");
  Diagnostics d;
  const Deck deck = read_deck(main.string(), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.files().size(), 3u);
  EXPECT_EQ(deck.files()[1].format, CardFormat::long_format);
  EXPECT_EQ(deck.files()[2].format, CardFormat::standard);
  EXPECT_EQ(deck.mesh().nodes.id, (std::vector<std::int64_t>{100000000001, 2}));
  EXPECT_EQ(deck.mesh().nodes.xyz[0], 1.5);
  EXPECT_EQ(deck.mesh().nodes.xyz[3], 2.5);
}

}  // namespace

// --- what is not a deck -----------------------------------------------------------------------

// Text without any keyword line and binary data are errors at the file's first line (or at the
// NUL byte), an empty file (comments at most) a warning, not a deck with "no errors": deck check
// passed all three silently, and deck diff called two of them equal.
TEST(Reader, WhatHasNoKeywordOrIsBinaryIsAnErrorAndAnEmptyFileAWarning) {
  {
    Diagnostics d;
    read_deck_text("hello\nworld\n", kName, d);
    const auto e = errors_of(d);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].where.line, 1);
    EXPECT_NE(e[0].message.find("no keyword in the file"), std::string::npos) << e[0].message;
  }
  for (const std::string text : {std::string(), std::string("\n  \n"), std::string("$ a comment only\n")}) {
    Diagnostics d;
    read_deck_text(text, kName, d);
    EXPECT_FALSE(d.has_errors()) << "'" << text << "'";
    ASSERT_EQ(d.all().size(), 1u) << "'" << text << "'";
    EXPECT_NE(d.all()[0].message.find("the file is empty"), std::string::npos) << d.all()[0].message;
  }
  Diagnostics d;
  read_deck_text(std::string("*KEYWORD\nab\0cd\n*NODE\n", 20), kName, d);
  const auto e = errors_of(d);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.line, 2);
  EXPECT_EQ(e[0].where.column, 3);
  EXPECT_NE(e[0].message.find("binary data (a NUL byte)"), std::string::npos) << e[0].message;
}

// An include (or the deck itself) that names a folder says so, not "file not found"; one that
// is a device (/dev/null) is read as it comes, and being empty it is a warning.
TEST(Reader, AnIncludeThatIsAFolderIsNamedAsSuchAndAnEmptyDeviceWarns) {
  const fs::path folder = fs::temp_directory_path() / ("reader_include_folder_" + std::to_string(::getpid()));
  fs::create_directories(folder / "sub");
  const fs::path deck = folder / "main.k";
  std::ofstream(deck) << "*KEYWORD\n*INCLUDE\nsub\n*INCLUDE\n/dev/null\n*END\n";
  Diagnostics d;
  read_deck(deck.string(), d);
  const auto e = errors_of(d);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].where.line, 3);
  EXPECT_NE(e[0].message.find("is a folder, not a file"), std::string::npos) << e[0].message;
  ASSERT_EQ(d.all().size(), 2u);
  EXPECT_EQ(d.all()[1].severity, Severity::warning);
  EXPECT_NE(d.all()[1].message.find("the included file is empty"), std::string::npos) << d.all()[1].message;
  Diagnostics main;
  read_deck((folder / "sub").string(), main);
  ASSERT_EQ(errors_of(main).size(), 1u);
  EXPECT_NE(errors_of(main)[0].message.find("is a folder, not a file"), std::string::npos);
  fs::remove_all(folder);
}
