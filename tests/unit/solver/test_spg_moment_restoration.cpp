// The spin that gives back the moment a kernel update would drop (spg_moment_restoration.hpp):
// exactly the dropped moment, no linear momentum, per group of the old kernel, the smallest such
// change, and a group that cannot spin about every axis left as it is and counted.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "solver/spg_moment_restoration.hpp"

using namespace solver;

namespace {

// Lists where each particle's group is given: every particle of a group neighbours all others.
NeighbourLists groups(const std::vector<int>& group_of) {
  NeighbourLists lists;
  lists.offset.push_back(0);
  for (std::size_t i = 0; i < group_of.size(); ++i) {
    for (std::size_t j = 0; j < group_of.size(); ++j)
      if (group_of[j] == group_of[i]) lists.index.push_back(static_cast<int>(j));
    lists.offset.push_back(lists.index.size());
  }
  return lists;
}

struct Cloud {
  std::vector<Vec3> x, path, v;
  std::vector<double> m;
};

// Eight particles at a unit cube's corners (masses 1 to 8 g) plus offset copies: a lead of the
// path over the positions and velocities that give a known moment.
Cloud cube(const Vec3& shift) {
  Cloud c;
  for (int k = 0; k < 8; ++k) {
    const Vec3 x = shift + Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    c.x.push_back(x);
    c.path.push_back(x + 1e-3 * Vec3(std::sin(k + 1.0), std::cos(2.0 * k), 0.5 * k - 1.0));
    c.v.push_back(Vec3(1.0 + k, -2.0 * k, 3.0 - k));
    c.m.push_back(1.0 + k);
  }
  return c;
}

void append(Cloud& to, const Cloud& from) {
  to.x.insert(to.x.end(), from.x.begin(), from.x.end());
  to.path.insert(to.path.end(), from.path.begin(), from.path.end());
  to.v.insert(to.v.end(), from.v.begin(), from.v.end());
  to.m.insert(to.m.end(), from.m.begin(), from.m.end());
}

Vec3 moment(const Cloud& c, const std::vector<Vec3>& about, std::size_t from, std::size_t to) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = from; i < to; ++i) sum += about[i].cross(c.m[i] * c.v[i]);
  return sum;
}

Vec3 momentum(const Cloud& c, std::size_t from, std::size_t to) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = from; i < to; ++i) sum += c.m[i] * c.v[i];
  return sum;
}

}  // namespace

TEST(SpgMomentRestoration, EachGroupGetsBackWhatItsPathLedByAndKeepsItsMomentum) {
  Cloud c = cube(Vec3::Zero());
  append(c, cube(Vec3(10.0, 0.0, 0.0)));  // a second fragment, not coupled to the first
  const std::vector<int> group_of{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1};
  const std::vector<unsigned char> receives(16, 1);
  const Vec3 moment_about_path[2] = {moment(c, c.path, 0, 8), moment(c, c.path, 8, 16)};
  const Vec3 momentum_before[2] = {momentum(c, 0, 8), momentum(c, 8, 16)};
  const Cloud before = c;
  const MomentRestoration r = restore_dropped_moment(groups(group_of), c.x, c.path, c.m, receives, c.v);
  EXPECT_EQ(r.unrestored, 0.0);
  double energy = 0.0;
  for (std::size_t i = 0; i < 16; ++i) energy += 0.5 * c.m[i] * (c.v[i].squaredNorm() - before.v[i].squaredNorm());
  EXPECT_NEAR(r.kinetic_energy, energy, 1e-12 * std::abs(energy));  // what it says it added
  for (int g = 0; g < 2; ++g) {
    SCOPED_TRACE(g);
    const std::size_t from = 8 * static_cast<std::size_t>(g), to = from + 8;
    // The moment about the positions after it is the moment about the path before it, per
    // group: round-off of eight terms of about 100 g mm^2/ms.
    EXPECT_LT((moment(c, c.x, from, to) - moment_about_path[g]).norm(), 1e-12 * 100.0);
    EXPECT_LT((momentum(c, from, to) - momentum_before[g]).norm(), 1e-12 * 100.0);
    // A rigid spin: the change's differences are w x (x_i - x_j) for one w, found from two pairs.
    const Vec3 d0 = c.v[from + 1] - before.v[from + 1] - (c.v[from] - before.v[from]);  // w x e_x
    const Vec3 d1 = c.v[from + 2] - before.v[from + 2] - (c.v[from] - before.v[from]);  // w x e_y
    const Vec3 w(d1.z(), -d0.z(), d0.y());
    for (std::size_t i = from; i < to; ++i) {
      const Vec3 expected = w.cross(c.x[i] - c.x[from]) + (c.v[from] - before.v[from]);
      EXPECT_LT((c.v[i] - before.v[i] - expected).norm(), 1e-12);
    }
  }
}

TEST(SpgMomentRestoration, NoLeadNothingChanged) {
  Cloud c = cube(Vec3(1.0, 2.0, 3.0));
  c.path = c.x;
  const Cloud before = c;
  const MomentRestoration r = restore_dropped_moment(groups(std::vector<int>(8, 0)), c.x, c.path, c.m,
                                                     std::vector<unsigned char>(8, 1), c.v);
  EXPECT_EQ(r.kinetic_energy, 0.0);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(c.v[i], before.v[i]);
}

TEST(SpgMomentRestoration, HeldParticlesTakeNothingAndTheOthersTakeItAll) {
  Cloud c = cube(Vec3::Zero());
  std::vector<unsigned char> receives(8, 1);
  receives[0] = receives[5] = 0;  // two corners held by constraints
  const Vec3 target = moment(c, c.path, 0, 8);
  const Vec3 momentum_before = momentum(c, 0, 8);
  const Cloud before = c;
  restore_dropped_moment(groups(std::vector<int>(8, 0)), c.x, c.path, c.m, receives, c.v);
  EXPECT_EQ(c.v[0], before.v[0]);
  EXPECT_EQ(c.v[5], before.v[5]);
  EXPECT_LT((moment(c, c.x, 0, 8) - target).norm(), 1e-12 * 100.0);
  EXPECT_LT((momentum(c, 0, 8) - momentum_before).norm(), 1e-12 * 100.0);
}

TEST(SpgMomentRestoration, AGroupOnOneLineKeepsWhatItCannotTakeAndSaysHowMuch) {
  // Two particles: no spin about the line through them, so the group is left as it is.
  Cloud c;
  c.x = {Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)};
  c.path = {Vec3(0.0, 1e-3, 0.0), Vec3(1.0, 0.0, 2e-3)};
  c.v = {Vec3(1.0, 2.0, 3.0), Vec3(-1.0, 0.5, 0.0)};
  c.m = {1.0, 2.0};
  const Vec3 dropped = moment(c, c.path, 0, 2) - moment(c, c.x, 0, 2);
  const Cloud before = c;
  const MomentRestoration r = restore_dropped_moment(groups({0, 0}), c.x, c.path, c.m, std::vector<unsigned char>{1, 1}, c.v);
  EXPECT_NEAR(r.unrestored, dropped.norm(), 1e-15);
  EXPECT_EQ(r.kinetic_energy, 0.0);
  EXPECT_EQ(c.v[0], before.v[0]);
  EXPECT_EQ(c.v[1], before.v[1]);
}
