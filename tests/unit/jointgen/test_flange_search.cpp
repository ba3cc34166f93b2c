// Flange search: the layers a joint's axis crosses, in order and with their parts and thickness;
// what it refuses and why (a part not asked for, a layer too skew, a patch that crosses a free
// edge, the wrong number of layers); and the shells of a deck read for it.

#include <gtest/gtest.h>

#include <cmath>

#include "jointgen/flange_search.hpp"
#include "jointgen/shell_surface.hpp"
#include "keyword/reader.hpp"

using namespace jointgen;

namespace {

// A flat n x n grid of square elements of size h from (x0, y0) at height z, tilted about the
// y axis by `tilt` degrees around its first edge, added to `s` as part `part`.
void add_plate(ShellSurface& s, std::int64_t part, double x0, double y0, double z, double length, double width, double h,
               double thickness, double tilt = 0.0) {
  const int nx = static_cast<int>(std::lround(length / h)), ny = static_cast<int>(std::lround(width / h));
  const int first = static_cast<int>(s.nodes.size());
  const double c = std::cos(tilt * M_PI / 180.0), sn = std::sin(tilt * M_PI / 180.0);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.nodes.push_back({x0 + i * h * c, y0 + j * h, z + i * h * sn});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = first + j * (nx + 1) + i;
      s.elements.push_back({a, a + 1, a + nx + 2, a + nx + 1});
      s.element_id.push_back(static_cast<std::int64_t>(s.elements.size()));
      s.part.push_back(part), s.thickness.push_back(thickness);
    }
}

// Two 20 x 20 mm sheets (parts 1 and 2, 1 mm and 1.5 mm thick) 1.25 mm apart, the upper one only
// over x < 14; a sheet far below (part 3); a sheet tilted 30 degrees above them from x = 6 on
// (part 5).
ShellSurface lap_joint() {
  ShellSurface s;
  add_plate(s, 1, 0.0, 0.0, 0.0, 20.0, 20.0, 2.0, 1.0);
  add_plate(s, 2, 0.0, 0.0, 1.25, 14.0, 20.0, 2.0, 1.5);
  add_plate(s, 3, 0.0, 0.0, -30.0, 20.0, 20.0, 2.0, 1.0);
  add_plate(s, 5, 6.0, 0.0, 1.8, 20.0, 20.0, 2.0, 1.0, 30.0);
  return s;
}

}  // namespace

TEST(FlangeSearch, FindsTheTwoSheetsOfALapJointInOrder) {
  const FlangeSearch search(lap_joint());
  FlangeQuery q;
  q.at = {7.0, 9.0, 0.6};
  q.normal = Point{0.0, 0.0, 1.0};
  q.patch_radius = 4.0;
  const FlangeResult r = search.find(q);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.layers.size(), 2u);
  EXPECT_EQ(r.layers[0].part, 1);
  EXPECT_EQ(r.layers[1].part, 2);
  EXPECT_NEAR(r.layers[0].distance, -0.6, 1e-12);
  EXPECT_NEAR(r.layers[1].distance, 0.65, 1e-12);
  EXPECT_NEAR(r.layers[1].point[2], 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(r.layers[1].thickness, 1.5);
  EXPECT_NEAR(r.layers[0].normal[2], 1.0, 1e-12);
  // Without a normal given the nearest sheet's normal is the axis (either sign): the same layers.
  q.normal.reset();
  const FlangeResult nearest = search.find(q);
  ASSERT_TRUE(nearest.error.empty()) << nearest.error;
  EXPECT_EQ(nearest.layers.size(), 2u);
  EXPECT_NEAR(std::fabs(nearest.axis[2]), 1.0, 1e-12);
}

TEST(FlangeSearch, SaysWhyAJointCannotBePlaced) {
  const FlangeSearch search(lap_joint());
  FlangeQuery q;
  q.normal = Point{0.0, 0.0, 1.0};
  // Past the upper sheet's end: one layer.
  q.at = {17.0, 9.0, 0.6};
  EXPECT_NE(search.find(q).error.find("found 1 shell layer"), std::string::npos) << search.find(q).error;
  // Only part 1 asked for: one layer, and the other named as left out.
  q.at = {7.0, 9.0, 0.6};
  q.parts = {1};
  const FlangeResult one = search.find(q);
  EXPECT_NE(one.error.find("found 1 shell layer"), std::string::npos) << one.error;
  EXPECT_NE(one.error.find("of parts not asked for, left out"), std::string::npos) << one.error;
  // The tilted sheet is crossed within the tolerance but at 30 degrees: left out, with a word.
  q.parts.clear();
  q.layers = 3;
  const FlangeResult skew = search.find(q);
  EXPECT_NE(skew.error.find("found 2 shell layers"), std::string::npos) << skew.error;
  EXPECT_NE(skew.error.find("crossed at more than 15 degrees"), std::string::npos) << skew.error;
  // Two millimetres from the upper sheet's free edge a patch of radius 4 does not fit.
  q.layers = 2;
  q.at = {12.0, 9.0, 0.6};
  q.patch_radius = 4.0;
  const FlangeResult edge = search.find(q);
  EXPECT_NE(edge.error.find("does not fit in part 2"), std::string::npos) << edge.error;
}

// The shells of a real deck: the two-scale coupon's 96 shells of part 3, 4 mm thick from their
// section; its solids are no flange. A point on a strip finds that one layer.
TEST(ShellSurface, ReadsTheShellsOfADeck) {
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck(COUPON_DECK, diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  std::vector<std::string> problems;
  const ShellSurface s = shell_surface(deck, problems);
  EXPECT_TRUE(problems.empty());
  ASSERT_EQ(s.elements.size(), 96u);
  for (std::size_t e = 0; e < s.elements.size(); ++e) {
    EXPECT_EQ(s.part[e], 3);
    EXPECT_DOUBLE_EQ(s.thickness[e], 4.0);
  }
  const FlangeSearch search(s);
  FlangeQuery q;
  q.at = {-9.0, 0.0, 0.5};
  q.layers = 1;
  const FlangeResult r = search.find(q);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.layers[0].part, 3);
  EXPECT_NEAR(std::fabs(r.layers[0].distance), 0.5, 1e-12);
}

// A shell whose thickness is negative (its own, or its section's T1) is named for that, not for a
// missing *SECTION_SHELL (which the user had given).
TEST(ShellSurface, ANegativeThicknessIsNamedAsSuch) {
  const std::string deck_text =
      "*KEYWORD\n*NODE\n       1             0.0             0.0             0.0\n       2             1.0             0.0             0.0\n"
      "       3             1.0             1.0             0.0\n       4             0.0             1.0             0.0\n"
      "*ELEMENT_SHELL\n       1       1       1       2       3       4\n       2       2       1       2       3       4\n"
      "       3       3       1       2       3       4\n"
      "*ELEMENT_SHELL_THICKNESS\n       4       1       1       2       3       4\n"
      "            -1.0            -1.0            -1.0            -1.0\n"
      "*PART\np\n         1         1         1\n*PART\nq\n         2         2         1\n*PART\nr\n         3         9         1\n"
      "*SECTION_SHELL\n         1         2\n       1.0\n*SECTION_SHELL\n         2         2\n      -0.5\n*END\n";
  keyword::Diagnostics diagnostics;
  const keyword::Deck deck = keyword::read_deck_text(deck_text, "/tmp/negative.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  std::vector<std::string> problems;
  const ShellSurface s = shell_surface(deck, problems);
  EXPECT_EQ(s.elements.size(), 1u);  // shell 1 only
  ASSERT_EQ(problems.size(), 3u);
  std::string all;
  for (const std::string& p : problems) all += p + "\n";
  EXPECT_NE(all.find("shell 2: its section's thickness T1 is -0.5, not positive"), std::string::npos) << all;
  EXPECT_NE(all.find("shell 3: no thickness (its part has no *SECTION_SHELL)"), std::string::npos) << all;
  EXPECT_NE(all.find("shell 4: negative thickness -1 (*ELEMENT_SHELL_THICKNESS)"), std::string::npos) << all;
}
