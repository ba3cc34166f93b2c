// The cell-grid neighbour search against brute force on a random cloud with supports that differ
// from particle to particle, for both kernel shapes: the same lists, each particle in its own,
// sorted; and a cloud on one plane (the grid is flat there) works too.

#include <gtest/gtest.h>

#include <vector>

#include "solver/neighbour_search.hpp"
#include "../../support/fixed_random.hpp"

using namespace solver;

namespace {

std::vector<int> brute_force(const std::vector<Vec3>& x, const std::vector<Vec3>& a, std::size_t i, KernelShape shape) {
  std::vector<int> list;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const Vec3 d = x[i] - x[j];
    const bool in = shape == KernelShape::spherical ? d.squaredNorm() < a[j].x() * a[j].x()
                                                    : (d.cwiseAbs().array() < a[j].array()).all();
    if (in) list.push_back(static_cast<int>(j));
  }
  return list;
}

}  // namespace

TEST(NeighbourSearch, MatchesBruteForceOnARandomCloud) {
  test_support::FixedRandom random(7u);
  auto next = [&] { return random.uniform(); };
  std::vector<Vec3> x, a;
  for (int i = 0; i < 2000; ++i) {
    x.emplace_back(10.0 * next(), 6.0 * next(), 3.0 * next());
    a.push_back(Vec3(0.5 + 0.5 * next(), 0.4 + 0.6 * next(), 0.3 + 0.3 * next()));  // boxes of their own
  }
  for (KernelShape shape : {KernelShape::cubical, KernelShape::spherical}) {
    const NeighbourLists lists = find_neighbours(x, a, shape);
    ASSERT_EQ(lists.offset.size(), x.size() + 1);
    std::size_t total = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::vector<int> expected = brute_force(x, a, i, shape);
      const std::vector<int> got(lists.index.begin() + static_cast<std::ptrdiff_t>(lists.offset[i]),
                                 lists.index.begin() + static_cast<std::ptrdiff_t>(lists.offset[i + 1]));
      ASSERT_EQ(got, expected) << "particle " << i;
      total += got.size();
    }
    EXPECT_GT(total, 4 * x.size());  // the cloud is dense enough for lists of several
  }
}

TEST(NeighbourSearch, FlatCloud) {
  std::vector<Vec3> x, a;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) x.emplace_back(i, j, 0.0), a.push_back(Vec3::Constant(1.5));
  const NeighbourLists lists = find_neighbours(x, a, KernelShape::cubical);
  EXPECT_EQ(lists.count(55), 9u);  // an interior lattice point: itself and its 8 around
  EXPECT_EQ(lists.count(0), 4u);   // a corner
}
