// The solver's model of a deck that includes one shell mesh twice, once as it is and once through
// *INCLUDE_TRANSFORM (offsets, a unit factor, a translation): node coordinates and counts, ids,
// the scaled section and material, and the total mass, all worked out by hand.

#include <gtest/gtest.h>

#include <algorithm>

#include "../../support/deck_test_support.hpp"
#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"

namespace {

using keyword::testing::TempDir;
using keyword::testing::all_messages;

// A unit square shell at the origin: thickness 0.5, density 2, E 1000.
const std::string kPlate =
    "*KEYWORD\n"
    "*NODE\n1,0.0,0.0,0.0\n2,1.0,0.0,0.0\n3,1.0,1.0,0.0\n4,0.0,1.0,0.0\n"
    "*ELEMENT_SHELL\n1,1,1,2,3,4\n"
    "*PART\nplate\n1,1,1\n"
    "*SECTION_SHELL\n1,2,0.8333,5\n0.5,0.5,0.5,0.5\n"
    "*MAT_ELASTIC\n1,2.0,1000.0,0.3\n"
    "*END\n";

int index_of(const std::vector<std::int64_t>& ids, std::int64_t id) {
  const auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

TEST(IncludeTransformModel, ShellMeshIncludedTwiceOnceTransformed) {
  TempDir dir;
  dir.write("plate.k", kPlate);
  // The copy: ids +10 (nodes, elements, parts, materials; sections through IDROFF), lengths x2
  // and masses x3 (FCTLEN, FCTMAS), then moved by (5,0,0).
  const auto main = dir.write("main.k",
                              "*KEYWORD\n*CONTROL_TERMINATION\n1.0\n*INCLUDE\nplate.k\n"
                              "*DEFINE_TRANSFORMATION\n1\nTRANSL,5.0,0.0,0.0\n"
                              "*INCLUDE_TRANSFORM\nplate.k\n10,10,10,10,0,0,0\n10\n3.0,1.0,2.0\n1\n*END\n");
  keyword::Diagnostics read;
  keyword::ReadOptions options;
  options.keep_mesh_text = false;
  const keyword::Deck deck = keyword::read_deck(main.string(), read, options);
  ASSERT_FALSE(read.has_errors()) << all_messages(read);
  keyword::Diagnostics built;
  const solver::Model model = solver::build_model(deck, built);
  ASSERT_FALSE(built.has_errors()) << all_messages(built);

  ASSERT_EQ(model.n_nodes(), 8u);
  ASSERT_EQ(model.n_shells(), 2u);
  for (const std::int64_t id : {1, 2, 3, 4, 11, 12, 13, 14}) EXPECT_GE(index_of(model.node_id, id), 0) << "node " << id;
  // Node 3 of the copy, (1,1,0): x2 gives (2,2,0), +(5,0,0) gives (7,2,0).
  const int n13 = index_of(model.node_id, 13);
  ASSERT_GE(n13, 0);
  EXPECT_DOUBLE_EQ(model.position[static_cast<std::size_t>(n13)].x(), 7.0);
  EXPECT_DOUBLE_EQ(model.position[static_cast<std::size_t>(n13)].y(), 2.0);
  EXPECT_DOUBLE_EQ(model.position[static_cast<std::size_t>(n13)].z(), 0.0);
  const int n3 = index_of(model.node_id, 3);  // the original stays where it was
  EXPECT_DOUBLE_EQ(model.position[static_cast<std::size_t>(n3)].x(), 1.0);

  const int s11 = index_of(model.shell_id, 11);
  ASSERT_GE(s11, 0);
  const auto& corners = model.shell_nodes[static_cast<std::size_t>(s11)];
  for (int k = 0; k < 4; ++k) EXPECT_EQ(model.node_id[static_cast<std::size_t>(corners[static_cast<std::size_t>(k)])], 11 + k);
  const solver::Part& part = model.parts[static_cast<std::size_t>(model.shell_part[static_cast<std::size_t>(s11)])];
  EXPECT_EQ(part.id, 11);
  EXPECT_DOUBLE_EQ(model.shell_thickness[static_cast<std::size_t>(s11)], 1.0);  // 0.5 x 2
  // E: stress, M L^-1 T^-2: 1000 x 3 / 2 = 1500; the original keeps 1000.
  EXPECT_DOUBLE_EQ(std::get<solver::ElasticMaterial>(model.materials[static_cast<std::size_t>(part.material)]).young, 1500.0);

  // Mass: 1 x 1 x 0.5 x 2 = 1 for the original; the copy 2 x 2 x 1.0 x (2 x 3 / 2^3) = 3.
  const solver::Domain domain(model);
  EXPECT_NEAR(domain.total_mass(), 4.0, 1e-12);
}

TEST(IncludeTransformModel, OffsetsThatCollideStopTheRead) {
  TempDir dir;
  dir.write("plate.k", kPlate);
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\nplate.k\n*INCLUDE_TRANSFORM\nplate.k\n0,0,10,10\n*END\n");
  keyword::Diagnostics read;
  (void)keyword::read_deck(main.string(), read);
  // Nodes 1-4 and element 1 twice: the include's zero IDNOFF and IDEOFF.
  EXPECT_EQ(read.n_errors(), 2u) << all_messages(read);
  const std::string messages = all_messages(read);
  EXPECT_NE(messages.find("plate.k:2:0: error: *NODE nid: node 1 and 3 more also defined by *NODE at"), std::string::npos) << messages;
  EXPECT_NE(messages.find("*ELEMENT_SHELL eid: element 1 also defined"), std::string::npos) << messages;
}

}  // namespace
