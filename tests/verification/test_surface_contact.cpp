// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE between solids (the contact of a joint's two sheets in a
// meso domain), verified through the whole model path (deck text, model builder, domain), each
// test with its expected number:
//  - a block of hexahedra dropped onto another (their meshes offset by half an element) bounces
//    off it: linear momentum kept to round-off, energy (kinetic, internal, contact) to 1 %, the
//    penetration a small fraction of the element size; without the contact card it goes in;
//  - the same onto a block of MC-SPG particles (the sheets' rings at a hole are particles);
//  - sliding while it hits: the friction impulse is the coefficient times the normal impulse;
//  - shells dragged over each other under a steady normal force slide at mu times it;
//  - blocks placed into each other are not thrown apart;
//  - a contact across the scales, and bad cards, named at their fields.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/spg_deck.hpp"

using namespace solver;
using test_support::build;
using test_support::field;
using test_support::ifield;

namespace {

constexpr int kPerSide = 5 * 5 * 3;  // nodes of one block

// A 1 x 1 x 0.5 mm block of 4 x 4 x 2 elements of 0.25 mm from `corner`: part `part`, nodes
// and elements numbered from `first` (x fastest), every node at `velocity`.
std::string block(int part, int first, const Vec3& corner, const Vec3& velocity) {
  std::string d = "*NODE\n", v = "*INITIAL_VELOCITY_NODE\n";
  auto id = [&](int i, int j, int k) { return first + (k * 5 + j) * 5 + i; };
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) {
        const Vec3 x = corner + 0.25 * Vec3(i, j, k);
        d += ifield(id(i, j, k), 8) + field(x.x(), 16) + field(x.y(), 16) + field(x.z(), 16) + "\n";
        v += ifield(id(i, j, k)) + field(velocity.x()) + field(velocity.y()) + field(velocity.z()) + "\n";
      }
  d += "*ELEMENT_SOLID\n";
  int e = first;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        d += ifield(e++, 8) + ifield(part, 8);
        for (int f = 0; f < 2; ++f)
          d += ifield(id(i, j, k + f), 8) + ifield(id(i + 1, j, k + f), 8) + ifield(id(i + 1, j + 1, k + f), 8) + ifield(id(i, j + 1, k + f), 8);
        d += "\n";
      }
  return d + v;
}

// The contact card between parts 1 and 2 (SSTYP = MSTYP = 3: part ids), friction `mu`.
std::string contact(double mu, int ssid = 1, int msid = 2) {
  return "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n" + ifield(ssid) + ifield(msid) + ifield(3) + ifield(3) + "\n" + field(mu) + field(mu) +
         "\n" + field(1.0) + field(1.0) + "\n";
}

struct Drop {
  Vec3 upper_momentum_change = Vec3::Zero();
  double momentum_error = 0.0;  // |change of the total momentum| / sum m |v| at the start
  double energy_ratio = 0.0;    // (kinetic + internal + contact) at the end / kinetic at the start
  double deepest = 0.0;         // the largest depth of an upper block's node below the lower's top face, mm
  std::size_t most_active = 0;
};

// The upper block (part 2, ids from 1001), shifted by half an element in x and y so that no node
// meets another, thrown from `gap` above the lower block (part 1, at rest; MC-SPG with `spg`).
Drop drop(const Vec3& velocity, double gap, double mu, bool with_contact, bool spg, double end) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n";
  d += block(1, 1, Vec3::Zero(), Vec3::Zero()) + block(2, 1001, Vec3(0.125, 0.125, 0.5 + gap), velocity);
  d += test_support::part(1, spg ? 2 : 1, 1) + test_support::part(2, 1, 1);
  d += "*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  if (spg) d += test_support::spg_section(2, 1.5, 0, 0, 1.0);
  d += "*MAT_ELASTIC\n" + ifield(1) + field(test_support::steel_density) + field(test_support::steel_modulus) +
       field(test_support::steel_poisson) + "\n";
  if (with_contact) d += contact(mu);
  const Model model = build(d + "*END\n");
  EXPECT_EQ(model.contacts.size(), with_contact ? 1u : 0u);
  Domain domain(model);
  Drop r;
  if (const auto failure = domain.step(domain.stable_time_step())) {
    ADD_FAILURE() << failure->message;
    return r;
  }
  const GlobalState start = domain.global();
  auto upper = [&](std::size_t n) { return model.node_id[n] > 1000; };
  double scale = 0.0;
  for (std::size_t n = 0; n < model.n_nodes(); ++n) scale += domain.masses()[n] * domain.velocities()[n].norm();
  auto upper_momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t n = 0; n < model.n_nodes(); ++n)
      if (upper(n)) p += domain.masses()[n] * domain.velocities()[n];
    return p;
  };
  const Vec3 upper_start = upper_momentum();
  while (domain.time() < end) {
    const auto failure = domain.step(domain.stable_time_step());
    EXPECT_FALSE(failure.has_value()) << failure->message;
    if (failure) return r;
    if (with_contact) r.most_active = std::max(r.most_active, domain.contacts().front().n_active());
    // Depth of each upper node below the lower block's top face where it is now (bilinear on
    // the top face's quad under it; the lower block barely moves sideways).
    const auto& x = domain.positions();
    auto top_z = [&](int i, int j) { return x[static_cast<std::size_t>(2 * 25 + j * 5 + i)].z(); };
    for (std::size_t n = 0; n < model.n_nodes(); ++n) {
      if (!upper(n) || x[n].x() <= 0.0 || x[n].x() >= 1.0 || x[n].y() <= 0.0 || x[n].y() >= 1.0) continue;
      const int i = std::min(3, static_cast<int>(x[n].x() / 0.25)), j = std::min(3, static_cast<int>(x[n].y() / 0.25));
      const double u = x[n].x() / 0.25 - i, w = x[n].y() / 0.25 - j;
      const double top = (1 - u) * (1 - w) * top_z(i, j) + u * (1 - w) * top_z(i + 1, j) + u * w * top_z(i + 1, j + 1) + (1 - u) * w * top_z(i, j + 1);
      r.deepest = std::max(r.deepest, top - x[n].z());
    }
  }
  const GlobalState& g = domain.global();
  r.upper_momentum_change = upper_momentum() - upper_start;
  r.momentum_error = (g.momentum - start.momentum).norm() / scale;
  r.energy_ratio = (g.kinetic + g.internal + g.contact) / start.kinetic;
  return r;
}

}  // namespace

// Dropped at 5 mm/ms from 0.05 mm above, the upper block bounces off the lower one. No external
// force acts: the total momentum is that of the start to round-off (2e-16 measured). Energy: the
// penalty stores and gives back, the trapezoid rule's error is O(dt^2): held to 1 % (1.7e-3
// measured). The soft-constraint penalty lets a node in by about F dt^2 / (0.1 m): held below a
// fiftieth of the element size, 0.005 mm (0.0009 measured). Without the card the block goes
// 0.45 mm into the other.
TEST(SurfaceContact, ABlockDroppedOnAnotherBouncesWithMomentumAndEnergyKept) {
  const Drop r = drop(Vec3(0.0, 0.0, -5.0), 0.05, 0.0, true, false, 0.1);
  EXPECT_GT(r.most_active, 0u);
  EXPECT_GT(r.upper_momentum_change.z(), 0.0) << "the block was not stopped";
  EXPECT_LT(r.momentum_error, 1e-10);
  EXPECT_NEAR(r.energy_ratio, 1.0, 0.01);
  EXPECT_LT(r.deepest, 0.005);
  const Drop through = drop(Vec3(0.0, 0.0, -5.0), 0.05, 0.0, false, false, 0.1);
  EXPECT_GT(through.deepest, 0.1) << "without the contact the block should go in";
}

// The same drop onto a block of MC-SPG particles (their element faces are the contact surface;
// energy 2.2e-3, depth 0.0004 mm measured).
TEST(SurfaceContact, ABlockDroppedOnParticlesBouncesWithMomentumAndEnergyKept) {
  const Drop r = drop(Vec3(0.0, 0.0, -5.0), 0.05, 0.0, true, true, 0.1);
  EXPECT_GT(r.upper_momentum_change.z(), 0.0) << "the block was not stopped";
  EXPECT_LT(r.momentum_error, 1e-10);
  EXPECT_NEAR(r.energy_ratio, 1.0, 0.01);
  EXPECT_LT(r.deepest, 0.005);
}

// Sliding at 5 mm/ms along the lower block while it hits it at 1 mm/ms, friction 0.2: with the
// sliding never stopping, the friction impulse is 0.2 times the normal impulse (each the upper
// block's change of momentum; 0.1999 measured), held to 2 %: the friction's spring is at mu N
// throughout a sliding that never stops.
TEST(SurfaceContact, SlidingTheFrictionImpulseIsMuTimesTheNormalOne) {
  constexpr double mu = 0.2;
  const Drop r = drop(Vec3(5.0, 0.0, -1.0), 0.01, mu, true, false, 0.06);
  ASSERT_GT(r.upper_momentum_change.z(), 0.0) << "no normal impulse";
  EXPECT_NEAR(-r.upper_momentum_change.x() / r.upper_momentum_change.z(), mu, 0.02 * mu);
  EXPECT_LT(r.momentum_error, 1e-10);
}

// Shells (*CONTACT_AUTOMATIC_SINGLE_SURFACE, the crash tube's folds): a 4 x 4 mm plate held
// 0.01 mm into the reach of a fixed 8 x 8 mm plate (their mid-surfaces 0.99 mm apart, 1 mm
// shells), so that the contact presses them with a steady normal force N (the held plate's z
// reaction), is dragged along it at 0.1 mm/ms, friction 0.2. Its x reaction is the friction:
// mu N within 2 % over the steady sliding (0.2000 measured, N = 1,127 N), whatever segments each
// node is over (the plates' nodes half an element apart). Friction capped by the sliding speed
// (k v dt, the form before the spring) gave 0.0033 N per N here, about v dt / 0.01 mm.
TEST(SurfaceContact, ShellsDraggedOverEachOtherSlideAtMuTimesTheNormalForce) {
  constexpr double mu = 0.2;
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(0.1) + "\n*NODE\n";
  std::string lower_set = "*SET_NODE_LIST\n" + ifield(1) + "\n", upper_set = "*SET_NODE_LIST\n" + ifield(2) + "\n";
  std::string elements = "*ELEMENT_SHELL\n";
  auto plate = [&](int part, int first, int n, const Vec3& corner, std::string& set) {
    auto id = [&](int i, int j) { return first + j * (n + 1) + i; };
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 x = corner + Vec3(2.0 * i, 2.0 * j, 0.0);  // 2 mm shells: the contact keeps its 1 mm
        d += ifield(id(i, j), 8) + field(x.x(), 16) + field(x.y(), 16) + field(x.z(), 16) + "\n";
        set += ifield(id(i, j)) + ((i + j * (n + 1)) % 8 == 7 ? "\n" : "");
      }
    set += "\n";
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        elements += ifield(first + j * n + i, 8) + ifield(part, 8) + ifield(id(i, j), 8) + ifield(id(i + 1, j), 8) +
                    ifield(id(i + 1, j + 1), 8) + ifield(id(i, j + 1), 8) + "\n";
  };
  plate(1, 1, 4, Vec3::Zero(), lower_set);
  plate(2, 101, 2, Vec3(1.0, 1.0, 0.99), upper_set);
  d += elements + lower_set + upper_set + test_support::part(1, 1, 1) + test_support::part(2, 1, 1);
  d += "*SECTION_SHELL\n" + ifield(1) + ifield(2) + field(1.0) + ifield(2) + "\n" + field(1.0) + field(1.0) + field(1.0) + field(1.0) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(test_support::steel_density) + field(test_support::steel_modulus) +
       field(test_support::steel_poisson) + "\n";
  // The lower plate fixed; the upper one held in z (its reaction: N), in y and in its rotations,
  // and dragged in x (its reaction: the friction).
  d += "*BOUNDARY_SPC_SET\n" + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*BOUNDARY_SPC_SET\n" + ifield(2) + ifield(0) + ifield(0) + ifield(1) + ifield(0) + ifield(1) + ifield(1) + ifield(1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(1) + ifield(0) + ifield(1) + field(0.1) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(2) + ifield(3) + ifield(0) + ifield(1) + field(0.0) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n";
  d += "*CONTACT_AUTOMATIC_SINGLE_SURFACE\n" + ifield(0) + ifield(0) + ifield(2) + "\n" + field(mu) + field(mu) + "\n" + field(1.0) +
       field(1.0) + "\n*END\n";
  const Model model = build(d);
  Domain domain(model);
  double friction = 0.0, normal = 0.0, time = 0.0;
  while (domain.time() < 0.1) {
    const double dt = domain.stable_time_step();
    const auto failure = domain.step(dt);
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (domain.time() < 0.05) continue;  // the spring loads over mu 0.01 mm of sliding
    for (const Reaction& reaction : domain.reactions()) {
      if (reaction.kind != "prescribed" || reaction.set != 2) continue;
      friction += std::abs(reaction.force.x()) * dt, normal += std::abs(reaction.force.z()) * dt;
    }
    time += dt;
  }
  ASSERT_GT(normal / time, 1.0) << "no normal force";
  EXPECT_NEAR(friction / normal, mu, 0.02 * mu) << "N = " << normal / time << " N";
}

// Blocks that start 0.1 mm into each other (a mesh placed so) are not thrown apart: a node's force
// follows its overlap beyond the one it had on coming into contact. Without that rule they fly
// apart with 289 N mm of kinetic energy (measured); with it, below 1e-9 N mm.
TEST(SurfaceContact, BlocksStartingInsideEachOtherAreNotThrownApart) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n";
  d += block(1, 1, Vec3::Zero(), Vec3::Zero()) + block(2, 1001, Vec3(0.125, 0.125, 0.4), Vec3::Zero());
  d += test_support::part(1, 1, 1) + test_support::part(2, 1, 1) + "*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(test_support::steel_density) + field(test_support::steel_modulus) +
       field(test_support::steel_poisson) + "\n" + contact(0.2) + "*END\n";
  const Model model = build(d);
  Domain domain(model);
  double most = 0.0;
  while (domain.time() < 0.02) {
    const auto failure = domain.step(domain.stable_time_step());
    ASSERT_FALSE(failure.has_value()) << failure->message;
    most = std::max(most, domain.global().kinetic);
  }
  EXPECT_LT(most, 1e-9);
}

// A contact between a part in a meso domain and one left in the macro model is an input error,
// not a contact silently dropped when the domains are split.
TEST(SurfaceContact, AContactAcrossScalesIsAnError) {
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(1, 1, Vec3::Zero(), Vec3::Zero()) +
                           block(2, 1001, Vec3(0.0, 0.0, 0.6), Vec3::Zero()) + test_support::part(1, 1, 1) + test_support::part(2, 1, 1) +
                           "*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n*MAT_ELASTIC\n" + ifield(1) + field(test_support::steel_density) +
                           field(test_support::steel_modulus) + "\n" + contact(0.2) + "*SET_PART_LIST\n" + ifield(9) + "\n" + ifield(1) +
                           "\n*TWOSCALE_MESO_DOMAIN\n" + ifield(1) + ifield(9) + "\n*END\n";
  bool named = false;
  for (const auto& d : test_support::build_errors(deck)) named |= d.field == "msid" && d.message.find("different scales") != std::string::npos;
  EXPECT_TRUE(named);
}

// A surface-to-surface contact without its second surface, and one with a part on both sides.
TEST(SurfaceContact, BadCardsAreNamedAtTheirFields) {
  const std::string blocks = block(1, 1, Vec3::Zero(), Vec3::Zero()) + block(2, 1001, Vec3(0.0, 0.0, 0.6), Vec3::Zero()) +
                             test_support::part(1, 1, 1) + test_support::part(2, 1, 1) + "*SECTION_SOLID\n" + ifield(1) + ifield(1) +
                             "\n*MAT_ELASTIC\n" + ifield(1) + field(test_support::steel_density) + field(test_support::steel_modulus) + "\n";
  for (const auto& [card, expected] : {std::pair{contact(0.2, 1, 0), "needs both surfaces"}, std::pair{contact(0.2, 1, 1), "on both surfaces"}}) {
    const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + blocks + card + "*END\n";
    bool named = false;
    for (const auto& d : test_support::build_errors(deck)) named |= d.field == "msid" && d.message.find(expected) != std::string::npos;
    EXPECT_TRUE(named) << expected;
  }
}
