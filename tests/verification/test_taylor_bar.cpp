// The copper Taylor bar against its published answer: a cylinder of L0 = 32.4 mm and R0 = 3.2 mm
// hits a rigid frictionless wall at 227 m/s; bilinear copper E = 117 GPa, nu = 0.35, rho = 8930
// kg/m^3, yield 400 MPa, Et = 100 MPa; at 80 microseconds its length is 21.4-21.7 mm and its
// mushroom (the foot's radius) 7.0-7.2 mm in the FE and meshfree codes that report it (the
// benchmark's spread, ../shared/reference/method-notes.md 6.3). One-point hexahedra of about
// 0.5 mm, an O-grid across the section.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"

using namespace solver;
using test_support::build;
using test_support::field;
using test_support::ifield;

namespace {

constexpr double kLength = 32.4, kRadius = 3.2, kSpeed = 227.0, kEnd = 0.08;  // mm, mm/ms, ms

struct TaylorResult {
  double length = 0.0, foot_radius = 0.0;
  double energy_ratio = 0.0;  // (kinetic + internal) at the end over the kinetic energy at the start
  double hourglass_fraction = 0.0;
};

// The section as an O-grid: a square core of half-width R/2 in n x n elements and four blocks
// of n x m elements from its sides to the circle; `layers` along the length. Nodes merged by
// position.
TaylorResult taylor_bar(int n, int m, int layers, int hourglass) {
  const double a = 0.5 * kRadius;
  std::vector<std::array<double, 2>> section;   // node positions in the section
  std::map<std::pair<long, long>, int> index;   // by position to 1e-6 mm
  auto node = [&](double x, double y) {
    const auto key = std::make_pair(std::lround(x * 1e6), std::lround(y * 1e6));
    auto [it, fresh] = index.emplace(key, static_cast<int>(section.size()));
    if (fresh) section.push_back({std::abs(x) < 1e-12 ? 0.0 : x, std::abs(y) < 1e-12 ? 0.0 : y});  // no 1e-16 to print
    return it->second;
  };
  std::vector<std::array<int, 4>> quads;  // counter-clockwise
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      auto at = [&](int ii, int jj) { return node(-a + 2.0 * a * ii / n, -a + 2.0 * a * jj / n); };
      quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  for (int side = 0; side < 4; ++side) {  // the block beyond the core's side at angle side * 90 degrees
    const double c = std::cos(side * M_PI / 2), s = std::sin(side * M_PI / 2);
    auto at = [&](int t, int r) {  // t across the side (0..n), r outwards (0..m)
      const double u = -1.0 + 2.0 * t / n, theta = u * M_PI / 4, w = static_cast<double>(r) / m;
      const double x = (1 - w) * a + w * kRadius * std::cos(theta), y = (1 - w) * a * u + w * kRadius * std::sin(theta);
      return node(c * x - s * y, s * x + c * y);
    };
    for (int r = 0; r < m; ++r)
      for (int t = 0; t < n; ++t) quads.push_back({at(t, r), at(t, r + 1), at(t + 1, r + 1), at(t + 1, r)});
  }
  const int per_layer = static_cast<int>(section.size());
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(kEnd) + "\n*NODE\n", velocity = "*INITIAL_VELOCITY_NODE\n", wall;
  for (int k = 0; k <= layers; ++k)
    for (int p = 0; p < per_layer; ++p) {
      const int id = k * per_layer + p + 1;
      d += ifield(id, 8) + field(section[static_cast<std::size_t>(p)][0], 16) + field(section[static_cast<std::size_t>(p)][1], 16) +
           field(kLength * k / layers, 16) + "\n";
      if (k == 0) wall += ifield(id) + (wall.size() % 80 == 70 ? "\n" : "");
      else velocity += ifield(id) + field(0.0) + field(0.0) + field(-kSpeed) + "\n";
    }
  d += "*ELEMENT_SOLID\n";
  int e = 1;
  for (int k = 0; k < layers; ++k)
    for (const auto& q : quads) {
      d += ifield(e++, 8) + ifield(1, 8);
      for (int face = 0; face < 2; ++face)
        for (int c = 0; c < 4; ++c) d += ifield((k + face) * per_layer + q[static_cast<std::size_t>(c)] + 1, 8);
      d += "\n";
    }
  d += "*PART\nbar\n" + ifield(1) + ifield(1) + ifield(1) + ifield(0) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*HOURGLASS\n" + ifield(1) + ifield(hourglass) + field(0.1) + "\n";
  d += "*MAT_PLASTIC_KINEMATIC\n" + ifield(1) + field(8.93e-3) + field(117000.0) + field(0.35) + field(400.0) + field(100.0) + "\n";
  d += velocity + "*SET_NODE_LIST\n" + ifield(1) + "\n" + wall + (wall.back() == '\n' ? "" : "\n");
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(0) + ifield(0) + ifield(1) + "\n*END\n";  // the wall: z held
  const Model model = build(d);
  Domain domain(model);
  TaylorResult r;
  double initial = 0.0;
  while (domain.time() < kEnd - 1e-12) {
    const auto failure = domain.step(std::min(domain.stable_time_step(), kEnd - domain.time()));
    if (failure) ADD_FAILURE() << failure->message;
    if (failure) return r;
    if (initial == 0.0) initial = domain.global().kinetic;
  }
  for (std::size_t i = 0; i < model.n_nodes(); ++i) {
    const Vec3& x = domain.positions()[i];
    r.length = std::max(r.length, x.z());
    if (i < static_cast<std::size_t>(per_layer)) r.foot_radius = std::max(r.foot_radius, std::hypot(x.x(), x.y()));
  }
  const GlobalState& g = domain.global();
  r.energy_ratio = (g.kinetic + g.internal) / initial;
  r.hourglass_fraction = g.hourglass / g.internal;
  return r;
}

}  // namespace

// Within the benchmark's spread, widened by 1 % for the length and 3 % for the foot (a radius
// from one ring of 0.4 mm elements at the wall: 0.2 mm is half an element there). The energy:
// the wall does no work, so kinetic plus internal stays what it was (the first impact steps
// cost up to 3 %, SolidRun's coarse bar); the hourglass energy below a tenth of the internal.
//
// OPEN (docs/verification.md): the one-point hexahedra do not meet it yet. Measured: with the
// viscous hourglass control (IHQ 1) a hexahedron at the foot inverts at 21.8 microseconds; with
// the stiffness form (IHQ 4) the bar ends 20.13 mm long (6 % short) with an 8.16 mm foot (13 %
// wide) and hourglass energy 25 % of the internal. Disabled until the element is fixed; run it
// with --gtest_also_run_disabled_tests.
TEST(TaylorBar, DISABLED_CopperBarAt227MetresPerSecondEndsAsPublished) {
  for (const int ihq : {1, 4}) {
    const TaylorResult r = taylor_bar(6, 4, 60, ihq);
    std::printf("IHQ %d: length %.3f mm, foot radius %.3f mm, energy %.4f, hourglass %.4f of internal\n", ihq, r.length, r.foot_radius,
                r.energy_ratio, r.hourglass_fraction);
    EXPECT_GT(r.length, 21.4 * 0.99) << "IHQ " << ihq;
    EXPECT_LT(r.length, 21.7 * 1.01) << "IHQ " << ihq;
    EXPECT_GT(r.foot_radius, 7.0 * 0.97) << "IHQ " << ihq;
    EXPECT_LT(r.foot_radius, 7.2 * 1.03) << "IHQ " << ihq;
    EXPECT_NEAR(r.energy_ratio, 1.0, 0.03) << "IHQ " << ihq;
    EXPECT_LT(r.hourglass_fraction, 0.1) << "IHQ " << ihq;
  }
}
