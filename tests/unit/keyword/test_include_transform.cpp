// *INCLUDE_TRANSFORM and *DEFINE_TRANSFORMATION against hand-worked answers: node coordinates
// translated, scaled and rotated; offsets of every id class; nested includes inheriting the
// transform; unit factors; the errors and warnings bad or unplaceable input gets; flattening.

#include <gtest/gtest.h>

#include <string>

#include "../../support/deck_test_support.hpp"
#include "keyword/deck_diff.hpp"
#include "keyword/reader.hpp"
#include "keyword/writer.hpp"

namespace {

using namespace keyword;
using namespace keyword::testing;

struct IncludeCards {
  std::string file;
  std::string offsets = "0,0,0,0,0,0,0";  // IDNOFF IDEOFF IDPOFF IDMOFF IDSOFF IDFOFF IDDOFF
  std::string card3 = "0";                // IDROFF, unused, PREFIX, SUFFIX
  std::string factors = "1.0,1.0,1.0";    // FCTMAS FCTTIM FCTLEN
  int tranid = 0;
};

std::string include_transform(const IncludeCards& c) {
  return "*INCLUDE_TRANSFORM\n" + c.file + "\n" + c.offsets + "\n" + c.card3 + "\n" + c.factors + "\n" +
         std::to_string(c.tranid) + "\n";
}

std::string define_transformation(int id, const std::string& steps) {
  return "*DEFINE_TRANSFORMATION\n" + std::to_string(id) + "\n" + steps;
}

const std::string kOneNode = "*KEYWORD\n*NODE\n1,1.0,2.0,3.0\n*END\n";

// Reads main.k (written with `main`) from a folder that also holds `files`.
Deck read_main(const TempDir& dir, const std::string& main, Diagnostics& d) {
  return read_deck(dir.write("main.k", main).string(), d);
}

// kOneNode's node (1, 2, 3) included through *DEFINE_TRANSFORMATION 1 made of `steps`.
Deck read_one_node_moved(const std::string& steps, Diagnostics& d) {
  TempDir dir;
  dir.write("mesh.k", kOneNode);
  return read_main(dir, define_transformation(1, steps) + include_transform({.file = "mesh.k", .tranid = 1}), d);
}

// The coordinates of the node with id `id`, or NaNs.
std::array<double, 3> node(const Deck& deck, std::int64_t id) {
  const NodeArrays& n = deck.mesh().nodes;
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n.id[i] == id) return {n.xyz[3 * i], n.xyz[3 * i + 1], n.xyz[3 * i + 2]};
  return {NAN, NAN, NAN};
}

bool has_message(const Diagnostics& d, Severity severity, const std::string& keyword, const std::string& field,
                 const std::string& part, int line = 0) {
  for (const auto& x : d.all())
    if (x.severity == severity && x.keyword == keyword && x.field == field &&
        x.message.find(part) != std::string::npos && (line == 0 || x.where.line == line))
      return true;
  return false;
}

TEST(IncludeTransform, TranslatesThenScalesInTheOrderListed) {
  Diagnostics d;
  const Deck deck = read_one_node_moved("TRANSL,10.0,0.0,0.0\nSCALE,2.0,2.0,2.0\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  // (1,2,3) + (10,0,0) = (11,2,3), times 2 = (22,4,6); scaling first would give (12,4,6).
  EXPECT_EQ(node(deck, 1), (std::array<double, 3>{22.0, 4.0, 6.0}));
}

TEST(IncludeTransform, ScaleBlankFactorsAreOne) {
  Diagnostics d;
  const Deck deck = read_one_node_moved("SCALE,,3.0\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(node(deck, 1), (std::array<double, 3>{1.0, 6.0, 3.0}));
}

TEST(IncludeTransform, RotatesNinetyDegreesAboutZ) {
  Diagnostics d;
  const Deck deck = read_one_node_moved("ROTATE,0.0,0.0,1.0,0.0,0.0,0.0,90.0\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  // Right-handed about +z: (x, y) -> (-y, x); z stays.
  const auto p = node(deck, 1);
  EXPECT_NEAR(p[0], -2.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_NEAR(p[2], 3.0, 1e-12);
}

TEST(IncludeTransform, RotatesAboutAnAxisThroughAPoint) {
  TempDir dir;
  dir.write("mesh.k", "*NODE\n1,2.0,0.0,0.0\n");
  Diagnostics d;
  // Axis +z through (1,0,0): the node is 1 along +x from it, so it ends 1 along +y: (1,1,0).
  const Deck deck = read_main(dir, define_transformation(1, "ROTATE,0.0,0.0,1.0,1.0,0.0,0.0,90.0\n") +
                                        include_transform({.file = "mesh.k", .tranid = 1}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const auto p = node(deck, 1);
  EXPECT_NEAR(p[0], 1.0, 1e-12);
  EXPECT_NEAR(p[1], 1.0, 1e-12);
  EXPECT_NEAR(p[2], 0.0, 1e-12);
}

TEST(IncludeTransform, RotatesAboutTheAxisOfTwoPoints) {
  Diagnostics d;
  // POINT 7 at (0,0,0) and POINT 8 at (0,0,5): the +z axis; -90 degrees: (x, y) -> (y, -x).
  const Deck deck = read_one_node_moved("POINT,7.0,0.0,0.0,0.0\nPOINT,8.0,0.0,0.0,5.0\nROTATE,7.0,8.0,-90.0\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  const auto p = node(deck, 1);
  EXPECT_NEAR(p[0], 2.0, 1e-12);
  EXPECT_NEAR(p[1], -1.0, 1e-12);
  EXPECT_NEAR(p[2], 3.0, 1e-12);
}

TEST(IncludeTransform, OffsetsEveryIdClass) {
  TempDir dir;
  dir.write("model.k",
            "*NODE\n1,0.0,0.0,0.0\n2,1.0,0.0,0.0\n3,1.0,1.0,0.0\n4,0.0,1.0,0.0\n"
            "*ELEMENT_SHELL\n1,1,1,2,3,4\n"
            "*PART\nplate\n1,1,1,0,1\n"
            "*SECTION_SHELL\n1\n1.0\n"
            "*MAT_ELASTIC\n1,7.85e-9,210000.0,0.3\n"
            "*HOURGLASS\n1,4\n"
            "*SET_NODE_LIST\n1\n1,2,3,4\n"
            "*DEFINE_CURVE\n1\n0.0,0.0\n1.0,1.0\n"
            "*BOUNDARY_PRESCRIBED_MOTION_SET_ID\n5,move\n1,1,2,1,1.0,9\n"
            "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n6,pair\n1,1,3,4\n\n\n"
            "*DATABASE_HISTORY_NODE\n3\n");
  Diagnostics d;
  // IDNOFF 1000, IDEOFF 2000, IDPOFF 300, IDMOFF 40, IDSOFF 50, IDFOFF 60, IDDOFF 70, IDROFF 80.
  const Deck deck = read_main(dir, include_transform({.file = "model.k", .offsets = "1000,2000,300,40,50,60,70", .card3 = "80"}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(d.n_warnings(), 0u) << all_messages(d);
  const MeshArrays& m = deck.mesh();
  EXPECT_EQ(m.nodes.id, (std::vector<std::int64_t>{1001, 1002, 1003, 1004}));
  EXPECT_EQ(m.shells.id, (std::vector<std::int64_t>{2001}));
  EXPECT_EQ(m.shells.part, (std::vector<std::int64_t>{301}));
  EXPECT_EQ(m.shells.nodes, (std::vector<std::int64_t>{1001, 1002, 1003, 1004}));
  const CardRecord& part = deck.find("PART").front()->cards[1];
  EXPECT_EQ(part.integer("pid"), 301);
  EXPECT_EQ(part.integer("secid"), 81);  // sections: IDROFF, as LS-DYNA lists no class for them
  EXPECT_EQ(part.integer("mid"), 41);
  EXPECT_EQ(part.integer("hgid"), 81);
  EXPECT_EQ(deck.find("SECTION_SHELL").front()->cards[0].integer("secid"), 81);
  EXPECT_EQ(deck.find("MAT_ELASTIC").front()->cards[0].integer("mid"), 41);
  EXPECT_EQ(deck.find("HOURGLASS").front()->cards[0].integer("hgid"), 81);
  const KeywordBlock& set = *deck.find("SET_NODE_LIST").front();
  EXPECT_EQ(set.cards[0].integer("sid"), 51);
  EXPECT_EQ(set.cards[1].integer("nid1"), 1001);
  EXPECT_EQ(set.cards[1].integer("nid4"), 1004);
  EXPECT_EQ(deck.find("DEFINE_CURVE").front()->cards[0].integer("lcid"), 61);
  const KeywordBlock& motion = *deck.find("BOUNDARY_PRESCRIBED_MOTION_SET_ID").front();
  EXPECT_EQ(motion.cards[0].integer("id"), 85);
  EXPECT_EQ(motion.cards[1].integer("nsid"), 51);
  EXPECT_EQ(motion.cards[1].integer("dof"), 1);  // not an id: unchanged
  EXPECT_EQ(motion.cards[1].integer("lcid"), 61);
  EXPECT_EQ(motion.cards[1].integer("vid"), 79);  // a *DEFINE_VECTOR: IDDOFF
  // SSTYP 3: SSID is a part; MSTYP 4: MSID is a node set.
  const KeywordBlock& contact = *deck.find("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID").front();
  EXPECT_EQ(contact.cards[0].integer("id"), 86);
  EXPECT_EQ(contact.cards[1].integer("ssid"), 301);
  EXPECT_EQ(contact.cards[1].integer("msid"), 51);
  EXPECT_EQ(deck.find("DATABASE_HISTORY_NODE").front()->cards[0].integer("id1"), 1003);
}

TEST(IncludeTransform, NestedIncludesInheritTheTransform) {
  TempDir dir;
  dir.write("inner.k", kOneNode);
  dir.write("scaled.k", kOneNode);
  // outer.k: a plain *INCLUDE (inherits the outer transform) and a transformed one of its own
  // (applied first, then the outer one).
  dir.write("outer.k", "*INCLUDE\ninner.k\n" + define_transformation(2, "SCALE,2.0,2.0,2.0\n") +
                           include_transform({.file = "scaled.k", .offsets = "10,0,0,0,0,0,0", .tranid = 2}));
  Diagnostics d;
  const Deck deck = read_main(dir, define_transformation(1, "TRANSL,10.0,0.0,0.0\n") +
                                        include_transform({.file = "outer.k", .offsets = "100,0,0,0,0,0,0", .tranid = 1}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.mesh().nodes.size(), 2u);
  EXPECT_EQ(node(deck, 101), (std::array<double, 3>{11.0, 2.0, 3.0}));  // inner.k: +100, +(10,0,0)
  // scaled.k: +10 and x2 first (node 11 at (2,4,6)), then +100 and +(10,0,0).
  EXPECT_EQ(node(deck, 111), (std::array<double, 3>{12.0, 4.0, 6.0}));
}

TEST(IncludeTransform, UnitFactorsScaleByDimension) {
  TempDir dir;
  dir.write("model.k",
            "*NODE\n1,1.0,2.0,3.0\n"
            "*SECTION_SHELL\n1\n1.5\n"
            "*MAT_ELASTIC\n1,8.0,200.0,0.3\n"
            "*CONTROL_TERMINATION\n10.0\n");
  Diagnostics d;
  // FCTMAS 2, FCTTIM 0.5, FCTLEN 10: density x 2/10^3, stress x 2/(10 * 0.25), time x 0.5.
  const Deck deck = read_main(dir, include_transform({.file = "model.k", .factors = "2.0,0.5,10.0"}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(node(deck, 1), (std::array<double, 3>{10.0, 20.0, 30.0}));
  EXPECT_DOUBLE_EQ(deck.find("SECTION_SHELL").front()->cards[1].real("t1"), 15.0);
  const CardRecord& mat = deck.find("MAT_ELASTIC").front()->cards[0];
  EXPECT_DOUBLE_EQ(mat.real("ro"), 0.016);
  EXPECT_DOUBLE_EQ(mat.real("e"), 160.0);
  EXPECT_DOUBLE_EQ(mat.real("pr"), 0.3);
  EXPECT_DOUBLE_EQ(deck.find("CONTROL_TERMINATION").front()->cards[0].real("endtim"), 5.0);
}

TEST(IncludeTransform, FieldsOfUnknownDimensionAreNamedNotScaled) {
  TempDir dir;
  dir.write("curve.k", "*DEFINE_CURVE\n1\n0.0,0.0\n1.0,4.0\n");
  Diagnostics d;
  const Deck deck = read_main(dir, include_transform({.file = "curve.k", .factors = "1.0,1.0,10.0"}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::warning, "*DEFINE_CURVE", "a1", "a1 o1")) << all_messages(d);
  EXPECT_DOUBLE_EQ(deck.find("DEFINE_CURVE").front()->cards[2].real("o1"), 4.0);
}

TEST(IncludeTransform, AKeywordWithoutSchemaIsNamedWhenIdsWouldMove) {
  TempDir dir;
  dir.write("weld.k", "*NODE\n1,0.0,0.0,0.0\n2,1.0,0.0,0.0\n*CONSTRAINED_SPOTWELD\n1,1,2\n");
  Diagnostics d;
  read_main(dir, include_transform({.file = "weld.k", .offsets = "100,0,0,0,0,0,0"}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::warning, "*CONSTRAINED_SPOTWELD", "", "ids not offset")) << all_messages(d);
}

TEST(IncludeTransform, PointsOutsideNodesAreNamedWhenNotMoved) {
  TempDir dir;
  dir.write("velocity.k", "*INITIAL_VELOCITY_NODE\n1,5.0\n");
  Diagnostics d;
  read_main(dir, define_transformation(1, "ROTATE,0.0,0.0,1.0,0.0,0.0,0.0,90.0\n") +
                     include_transform({.file = "velocity.k", .tranid = 1}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::warning, "*INITIAL_VELOCITY_NODE", "vx", "not moved")) << all_messages(d);
}

TEST(IncludeTransform, PrefixAndSuffixGoOnTitles) {
  TempDir dir;
  dir.write("part.k", "*PART\nplate\n1,1,1\n*SECTION_SHELL_TITLE\nthin\n1\n1.0\n");
  Diagnostics d;
  const Deck deck = read_main(dir, include_transform({.file = "part.k", .card3 = "0,,left,v2"}), d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  EXPECT_EQ(deck.find("PART").front()->cards[0].text("heading"), "left.plate.v2");
  EXPECT_EQ(deck.find("SECTION_SHELL_TITLE").front()->cards[0].text("title"), "left.thin.v2");
}

TEST(IncludeTransform, MissingTranidIsAnErrorAtItsField) {
  TempDir dir;
  dir.write("mesh.k", kOneNode);
  Diagnostics d;
  read_main(dir, include_transform({.file = "mesh.k", .tranid = 7}), d);
  // main.k: *INCLUDE_TRANSFORM at line 1, the TRANID card at line 6.
  EXPECT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::error, "*INCLUDE_TRANSFORM", "tranid", "no *DEFINE_TRANSFORMATION with TRANID 7", 6))
      << all_messages(d);
  EXPECT_NE(to_string(d.all().front()).find("main.k:6"), std::string::npos) << all_messages(d);
}

TEST(IncludeTransform, UnsupportedOptionIsNamed) {
  Diagnostics d;
  (void)read_one_node_moved("TRANSL,1.0\nMIRROR,0.0,0.0,0.0,1.0,0.0,0.0\n", d);
  EXPECT_EQ(d.n_errors(), 1u) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::error, "*DEFINE_TRANSFORMATION", "option", "MIRROR is not supported", 4))
      << all_messages(d);
}

TEST(IncludeTransform, DegenerateRotationIsAnError) {
  Diagnostics d;
  (void)read_one_node_moved("ROTATE,0.0,0.0,0.0,1.0,0.0,0.0,90.0\n", d);
  EXPECT_TRUE(has_message(d, Severity::error, "*DEFINE_TRANSFORMATION", "a1", "axis direction A1-A3 is zero"))
      << all_messages(d);
}

TEST(IncludeTransform, OffsetsThatMakeIdsCollideAreErrors) {
  TempDir dir;
  dir.write("mesh.k", "*NODE\n1,0.0,0.0,0.0\n2,1.0,0.0,0.0\n3,1.0,1.0,0.0\n*ELEMENT_SHELL\n1,1,1,2,3,3\n");
  Diagnostics d;
  // The mesh itself, then again with IDNOFF 1 and IDEOFF 0: nodes 2 and 3 and element 1 twice.
  read_main(dir, "*INCLUDE\nmesh.k\n" + include_transform({.file = "mesh.k", .offsets = "1,0,0,0,0,0,0"}), d);
  EXPECT_EQ(d.n_errors(), 2u) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::error, "*NODE", "nid", "node 2 and 1 more also defined by *NODE at")) << all_messages(d);
  EXPECT_TRUE(has_message(d, Severity::error, "*ELEMENT_SHELL", "eid", "element 1 also defined")) << all_messages(d);
}

TEST(IncludeTransform, NegativeOffsetIsAnError) {
  TempDir dir;
  dir.write("mesh.k", kOneNode);
  Diagnostics d;
  read_main(dir, include_transform({.file = "mesh.k", .offsets = "-5,0,0,0,0,0,0"}), d);
  EXPECT_TRUE(has_message(d, Severity::error, "*INCLUDE_TRANSFORM", "idnoff", "negative", 3)) << all_messages(d);
}

TEST(IncludeTransform, MissingFileIsAnErrorNamingTheKeyword) {
  TempDir dir;
  Diagnostics d;
  read_main(dir, include_transform({.file = "absent.k"}), d);
  EXPECT_TRUE(has_message(d, Severity::error, "*INCLUDE_TRANSFORM", "filename", "file not found", 2)) << all_messages(d);
}

TEST(IncludeTransform, FlattenWritesTheTransformedDeckAndTheIncludeKeepsItsText) {
  TempDir dir;
  dir.write("mesh.k", "*KEYWORD\n*NODE\n1,1.0,2.0,3.0\n2,2.0,2.0,3.0\n3,2.0,3.0,3.0\n*ELEMENT_SHELL\n1,1,1,2,3,3\n*PART\nplate\n1,1,1\n*END\n");
  Diagnostics d;
  const Deck deck = read_main(dir, "*KEYWORD\n" + define_transformation(1, "TRANSL,10.0,0.0,0.0\n") +
                                        include_transform({.file = "mesh.k", .offsets = "100,200,300,0,0,0,0", .tranid = 1}) +
                                        "*END\n", d);
  ASSERT_FALSE(d.has_errors()) << all_messages(d);
  WriteOptions flat;
  flat.flatten = true;
  const std::string text = write_deck(deck, flat);
  EXPECT_EQ(text.find("*INCLUDE_TRANSFORM"), std::string::npos) << text;
  Diagnostics again;
  const Deck flattened = read_deck_text(text, (dir.path() / "flat.k").string(), again);
  ASSERT_FALSE(again.has_errors()) << all_messages(again);
  EXPECT_EQ(node(flattened, 101), (std::array<double, 3>{11.0, 2.0, 3.0}));
  EXPECT_EQ(flattened.mesh().shells.id.front(), 201);
  EXPECT_EQ(flattened.mesh().shells.part.front(), 301);
  EXPECT_EQ(flattened.find("PART").front()->cards[1].integer("pid"), 301);
  EXPECT_TRUE(diff_decks(deck, flattened).equal());
  // The included file written on its own is its text: its *INCLUDE_TRANSFORM still applies.
  WriteOptions include_file;
  include_file.file = 1;
  const std::string own = write_deck(deck, include_file);
  EXPECT_NE(own.find("1,1.0,2.0,3.0"), std::string::npos) << own;
  // And the main file, canonically rewritten, reads back to the same deck.
  Diagnostics reread;
  const Deck formatted = read_deck_text(write_deck(deck), (dir.path() / "main.k").string(), reread);
  ASSERT_FALSE(reread.has_errors()) << all_messages(reread);
  EXPECT_TRUE(diff_decks(deck, formatted).equal());
}

TEST(IncludeTransform, NotFollowedWhenIncludesAreOff) {
  Diagnostics d;
  ReadOptions options;
  options.follow_includes = false;
  const Deck deck = read_deck_text(include_transform({.file = "absent.k", .tranid = 3}), "/tmp/main.k", d, options);
  EXPECT_FALSE(d.has_errors()) << all_messages(d);
  ASSERT_EQ(deck.find("INCLUDE_TRANSFORM").size(), 1u);
  EXPECT_EQ(deck.find("INCLUDE_TRANSFORM").front()->cards.back().integer("tranid"), 3);
}

}  // namespace
