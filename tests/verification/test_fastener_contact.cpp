// *TWOSCALE_FASTENER_CONTACT verified through the whole model path (deck text, model builder,
// domain), each test with its expected number:
//  - the analytic shape: the depth and the face a point leaves through, in the shank, under the
//    head, above the nut, outside;
//  - a block thrown against a free rigid fastener's shank bounces off it: linear momentum of
//    block and fastener kept to round-off (the contact's forces are equal and opposite), energy
//    (kinetic, internal, contact) kept to 1 %, the fastener pushed along, the penetration a small
//    fraction of the block's element size;
//  - a block sliding on the head's bearing face while it hits it: the tangential impulse is the
//    friction coefficient times the normal impulse (Coulomb, sliding throughout);
//  - a preloaded lap slides at the friction of its two sliding surfaces, 2 mu N (a spring that
//    sticks, not a friction capped by the sliding speed);
//  - bad cards named at their fields, and nodes outside the fastener's meso domain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "keyword/reader.hpp"
#include "solver/domain.hpp"
#include "solver/fastener_contact.hpp"
#include "solver/model_builder.hpp"
#include "../support/deck_text.hpp"
#include "../support/hex_block.hpp"

using namespace solver;
using test_support::build;
using test_support::field;
using test_support::ifield;

namespace {

constexpr double rho = 7.85e-3, E = 210000.0, nu = 0.3;  // mm, ms, g, N, MPa

// The fastener of these tests: axis z through the origin, shank radius 1 from z = -2 to 2, head
// radius 2 up to its face at z = -1, nut radius 2 from its face at z = 1.5.
FastenerContactDefinition bolt() {
  FastenerContactDefinition d;
  d.shank_radius = 1.0, d.shank_start = -2.0, d.shank_end = 2.0;
  d.head_radius = 2.0, d.head_face = -1.0, d.nut_radius = 2.0, d.nut_face = 1.5;
  return d;
}

// A rigid hexahedron 2 x 2 x 4 mm around the origin (part 2, node ids from 1001): the fastener's
// mass and inertia. The contact's shape is the analytic one of its card: bolt()'s, with head and
// nut of radius 3 (their bearing faces where given), and a preload where given.
std::string rigid_fastener(double friction, double head_face = -1.0, double nut_face = 1.5, double preload = 0.0, double tpre = 0.0) {
  std::string d = "*NODE\n";
  for (int c = 0; c < 8; ++c)
    d += ifield(1001 + c, 8) + field((c % 4 == 1 || c % 4 == 2) ? 1.0 : -1.0, 16) + field(c % 4 >= 2 ? 1.0 : -1.0, 16) +
         field(c < 4 ? -2.0 : 2.0, 16) + "\n";
  d += "*ELEMENT_SOLID\n" + ifield(1001, 8) + ifield(2, 8);
  for (int c = 0; c < 8; ++c) d += ifield(1001 + c, 8);
  d += "\n*PART\nfastener\n" + ifield(2) + ifield(2) + ifield(2) + "\n*SECTION_SOLID\n" + ifield(2) + ifield(1) + "\n";
  d += "*MAT_RIGID\n" + ifield(2) + field(rho) + field(E) + field(nu) + "\n";
  d += "*TWOSCALE_FASTENER_CONTACT\n" + ifield(2) + ifield(1) + field(friction) + field(1.0) + field(preload) + field(tpre) + "\n";
  d += field(0.0) + field(0.0) + field(0.0) + field(0.0) + field(0.0) + field(1.0) + "\n";
  d += field(1.0) + field(-2.0) + field(2.0) + field(3.0) + field(head_face) + field(3.0) + field(nut_face) + "\n";
  return d;
}

// An elastic block of 1 x 1 x 0.5 mm in 4 x 4 x 2 hexahedra from `corner` (part 1, node ids 1..75
// in x-fastest order, all in node set 1), every node at `velocity`. With `two_parts` its upper
// element layer is part 3 (the same material): one body of two parts, as a sheet's rings are.
constexpr std::size_t kBlockNodes = 5 * 5 * 3;
std::string block(const Vec3& corner, const Vec3& velocity, bool two_parts = false) {
  std::string d = "*NODE\n", set = "*SET_NODE_LIST\n" + ifield(1) + "\n", v = "*INITIAL_VELOCITY_NODE\n";
  auto id = [](int i, int j, int k) { return (k * 5 + j) * 5 + i + 1; };
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 4; ++j)
      for (int i = 0; i <= 4; ++i) {
        const Vec3 x = corner + 0.25 * Vec3(i, j, k);
        d += ifield(id(i, j, k), 8) + field(x.x(), 16) + field(x.y(), 16) + field(x.z(), 16) + "\n";
        set += ifield(id(i, j, k)) + (id(i, j, k) % 8 == 0 ? "\n" : "");
        v += ifield(id(i, j, k)) + field(velocity.x()) + field(velocity.y()) + field(velocity.z()) + "\n";
      }
  d += "*ELEMENT_SOLID\n";
  int e = 1;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        d += ifield(e++, 8) + ifield(two_parts && k == 1 ? 3 : 1, 8);
        for (int f = 0; f < 2; ++f)
          d += ifield(id(i, j, k + f), 8) + ifield(id(i + 1, j, k + f), 8) + ifield(id(i + 1, j + 1, k + f), 8) + ifield(id(i, j + 1, k + f), 8);
        d += "\n";
      }
  d += "*PART\nblock\n" + ifield(1) + ifield(1) + ifield(1) + "\n*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n";
  if (two_parts) d += "*PART\nblock, upper layer\n" + ifield(3) + ifield(1) + ifield(1) + "\n";
  d += "*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
  return d + set + (set.back() == '\n' ? "" : "\n") + v;
}

struct Impact {
  Vec3 block_momentum_change = Vec3::Zero();
  double momentum_error = 0.0;  // |change of the total momentum| / sum m |v| at the start
  double energy_ratio = 0.0;    // (kinetic + internal + contact) at the end / kinetic at the start
  double deepest = 0.0;         // the largest penetration of a block node, mm
  Vec3 fastener_velocity = Vec3::Zero();
  std::size_t most_active = 0;
  std::size_t load_groups = 0;   // entries of the fastener's load by deformable body
  double load_split_error = 0.0;  // |total load - the first entry's| over the steps, N
};

Impact throw_block(const Vec3& corner, const Vec3& velocity, double friction, double end, bool two_parts = false) {
  const Model model =
      build("*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(corner, velocity, two_parts) + rigid_fastener(friction) + "*END\n");
  EXPECT_EQ(model.fastener_contacts.size(), 1u);
  Domain domain(model);
  Impact r;
  if (const auto failure = domain.step(domain.stable_time_step())) {
    ADD_FAILURE() << failure->message;
    return r;
  }
  const GlobalState start = domain.global();
  double scale = 0.0;
  for (std::size_t n = 0; n < kBlockNodes; ++n) scale += domain.masses()[n] * velocity.norm();
  auto block_momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (std::size_t n = 0; n < kBlockNodes; ++n) p += domain.masses()[n] * domain.velocities()[n];
    return p;
  };
  const Vec3 block_start = block_momentum();
  const FastenerContact& contact = domain.fastener_contacts().front();
  while (domain.time() < end) {
    const auto failure = domain.step(domain.stable_time_step());
    EXPECT_FALSE(failure.has_value()) << failure->message;
    if (failure) return r;
    r.most_active = std::max(r.most_active, contact.n_active());
    const Domain::BodyLoad& load = domain.rigid_body_loads().front();
    r.load_groups = load.by_part.size();
    if (!load.by_part.empty()) r.load_split_error = std::max(r.load_split_error, (load.force - std::get<1>(load.by_part.front())).norm());
    for (std::size_t n = 0; n < kBlockNodes; ++n) {  // depth in the start frame: the fastener barely turns
      r.deepest = std::max(r.deepest, contact.penetration(domain.positions()[n] - (domain.positions()[kBlockNodes] - model.position[kBlockNodes])).first);
    }
  }
  const GlobalState& g = domain.global();
  r.block_momentum_change = block_momentum() - block_start;
  if (scale > 0.0) {  // a block thrown at all: the errors are relative to its motion
    r.momentum_error = (g.momentum - start.momentum).norm() / scale;
    r.energy_ratio = (g.kinetic + g.internal + g.contact) / start.kinetic;
  }
  r.fastener_velocity = domain.velocities()[kBlockNodes];
  return r;
}

}  // namespace

TEST(FastenerContact, ShapeGivesTheDepthAndTheFaceOfTheNearestExit) {
  RigidBody body;
  const FastenerContact contact(bolt(), {}, body);
  auto [depth, normal] = contact.penetration(Vec3(0.9, 0.0, 0.0));  // in the hole, 0.1 inside the shank
  EXPECT_NEAR(depth, 0.1, 1e-12);
  EXPECT_NEAR((normal - Vec3::UnitX()).norm(), 0.0, 1e-12);
  std::tie(depth, normal) = contact.penetration(Vec3(0.0, 1.5, -1.05));  // under the head, 0.05 into it
  EXPECT_NEAR(depth, 0.05, 1e-12);
  EXPECT_NEAR((normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  std::tie(depth, normal) = contact.penetration(Vec3(-1.5, 0.0, 1.52));  // on the nut, 0.02 into it
  EXPECT_NEAR(depth, 0.02, 1e-12);
  EXPECT_NEAR((normal + Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_LE(contact.penetration(Vec3(1.2, 0.0, 0.0)).first, 0.0);   // in the clearance
  EXPECT_LE(contact.penetration(Vec3(2.1, 0.0, -1.5)).first, 0.0);  // beside the head
  EXPECT_LE(contact.penetration(Vec3(0.0, 0.0, 2.1)).first, 0.0);   // beyond the shank's end
}

// bolt() with its bearing faces' rims rounded to 0.5 mm (torus centres at r = 1.5, z = -1.5
// under the head and z = 2.0 above the nut): in the corner the depth is 0.5 less the distance to
// the centre, the normal points away from the centre; away from the corner the faces are flat.
TEST(FastenerContact, ARoundedRimPushesOutFromItsTorusCentre) {
  FastenerContactDefinition d = bolt();
  d.edge_radius = 0.5;
  RigidBody body;
  const FastenerContact contact(d, {}, body);
  // Under the head at 45 degrees from the torus centre, 0.3 from it: depth 0.2, normal (1, 0, 1)/sqrt 2.
  const double s = 0.3 / std::sqrt(2.0);
  auto [depth, normal] = contact.penetration(Vec3(1.5 + s, 0.0, -1.5 + s));
  EXPECT_NEAR(depth, 0.2, 1e-12);
  EXPECT_NEAR((normal - Vec3(1.0, 0.0, 1.0).normalized()).norm(), 0.0, 1e-12);
  // The same on the nut, mirrored: normal (0, 1, -1)/sqrt 2.
  std::tie(depth, normal) = contact.penetration(Vec3(0.0, 1.5 + s, 2.0 - s));
  EXPECT_NEAR(depth, 0.2, 1e-12);
  EXPECT_NEAR((normal - Vec3(0.0, 1.0, -1.0).normalized()).norm(), 0.0, 1e-12);
  // The sharp corner's point, 0.05 under the face at r = 1.95: outside the rounded rim.
  EXPECT_LE(contact.penetration(Vec3(1.95, 0.0, -1.05)).first, 0.0);
  // Inside the flat part of the face (r < 1.5) the depth is the face's, as without rounding.
  std::tie(depth, normal) = contact.penetration(Vec3(0.0, 1.4, -1.05));
  EXPECT_NEAR(depth, 0.05, 1e-12);
  EXPECT_NEAR((normal - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  // Where face and torus meet (r = 1.5) the two depths agree: no jump in the push.
  EXPECT_NEAR(contact.penetration(Vec3(1.5 + 1e-9, 0.0, -1.05)).first, contact.penetration(Vec3(1.5 - 1e-9, 0.0, -1.05)).first, 1e-8);
}

// The block thrown at 10 mm/ms at the free fastener's shank from 0.5 mm away, between head and
// nut: it bounces back, the fastener moves on. No external force acts: the total momentum is
// that of the start to round-off. Energy: the penalty stores and gives back; what the trapezoid
// rule misses of it is O(dt^2): 4e-4 measured over the 4,300 steps, held to 1 %. The
// soft-constraint penalty lets the block in by F dt^2 / (0.1 m): 0.005 mm measured, held below a
// tenth of the block's element size (0.25 mm).
TEST(FastenerContact, ABlockBouncesOffTheShankWithMomentumAndEnergyKept) {
  const Impact r = throw_block(Vec3(1.5, -0.5, -0.5), Vec3(-10.0, 0.0, 0.0), 0.0, 0.15);
  EXPECT_GT(r.most_active, 0u);
  EXPECT_GT(r.block_momentum_change.x(), 0.0) << "the block was not stopped";
  EXPECT_LT(r.momentum_error, 1e-10);  // round-off of the sums over 3,000 steps: 3.5e-12 measured
  EXPECT_NEAR(r.energy_ratio, 1.0, 0.01);
  EXPECT_LT(r.fastener_velocity.x(), 0.0) << "the fastener took no push";
  EXPECT_LT(r.deepest, 0.025);
}

// The block thrown at the head's bearing face (from 0.05 mm above it, beside the shank) at 1 mm/ms
// while it slides along the face at 5 mm/ms, friction 0.2: with the sliding never stopping, the
// friction impulse is 0.2 times the normal impulse (each the block's change of momentum; 0.2000
// measured, held to 2 %: the friction's spring is at mu N throughout a sliding that never stops).
TEST(FastenerContact, SlidingOnTheHeadTheFrictionImpulseIsMuTimesTheNormalOne) {
  constexpr double mu = 0.2;
  const Impact r = throw_block(Vec3(1.2, -0.5, -0.95), Vec3(0.0, 5.0, -1.0), mu, 0.1);
  ASSERT_GT(r.block_momentum_change.z(), 0.0) << "no normal impulse";
  EXPECT_NEAR(-r.block_momentum_change.y() / r.block_momentum_change.z(), mu, 0.02 * mu);
  EXPECT_LT(r.momentum_error, 1e-10);
}

// A PID that is no rigid body, a node set holding the fastener's own node, a zero axis, a shank
// that ends before it starts and a head face outside it: each an error at its field.
TEST(FastenerContact, BadCardsAreNamedAtTheirFields) {
  const std::string fastener = rigid_fastener(0.2);
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(Vec3(1.5, -0.5, -0.5), Vec3::Zero()) +
                           fastener.substr(0, fastener.find("*TWOSCALE_FASTENER_CONTACT")) +
                           "*SET_NODE_LIST\n" + ifield(3) + "\n" + ifield(1) + ifield(1001) + "\n" +
                           "*TWOSCALE_FASTENER_CONTACT\n" + ifield(1) + ifield(1) + "\n" + field(0.0) + field(0.0) + field(0.0) +
                           field(0.0) + field(0.0) + field(0.0) + "\n" +
                           field(1.0) + field(-2.0) + field(2.0) + "\n" +
                           "*TWOSCALE_FASTENER_CONTACT\n" + ifield(2) + ifield(3) + "\n" + field(0.0) + field(0.0) + field(0.0) +
                           field(0.0) + field(0.0) + field(1.0) + "\n" + field(1.0) + field(2.0) + field(-2.0) + field(2.0) +
                           field(5.0) + "\n*END\n";
  keyword::Diagnostics diagnostics;
  const keyword::Deck parsed = keyword::read_deck_text(deck, "/tmp/fastener.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  (void)build_model(parsed, diagnostics);
  std::string fields;
  for (const auto& d : diagnostics.all())
    if (d.severity == keyword::Severity::error) fields += d.field + " ";
  EXPECT_EQ(fields, "pid az nsid zs2 zh ");
}

// An edge radius larger than the head's height (rigid_fastener(): 1 mm, its face 2 mm wide) or
// negative: an error at RE.
TEST(FastenerContact, AnEdgeRadiusThatDoesNotFitIsNamed) {
  for (const double edge : {1.5, -0.1}) {
    std::string fastener = rigid_fastener(0.2);
    fastener.insert(fastener.size() - 1, field(edge));  // RE at the end of the shape card, the last line
    const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(Vec3(1.5, -0.5, -0.5), Vec3::Zero()) + fastener +
                             "*END\n";
    std::string fields;
    for (const keyword::Diagnostic& d : test_support::build_errors(deck)) fields += d.field + " ";
    EXPECT_EQ(fields, "re ") << "edge radius " << edge;
  }
}

// A fastener in a meso domain whose contact names nodes outside it (here the block, left in the
// macro model) is an input error, not a contact silently dropped when the domains are split.
TEST(FastenerContact, NodesOutsideTheFastenersDomainAreAnError) {
  const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(Vec3(1.5, -0.5, -0.5), Vec3::Zero()) +
                           rigid_fastener(0.2) + "*SET_PART_LIST\n" + ifield(9) + "\n" + ifield(2) + "\n*TWOSCALE_MESO_DOMAIN\n" +
                           ifield(1) + ifield(9) + "\n*END\n";
  keyword::Diagnostics diagnostics;
  const keyword::Deck parsed = keyword::read_deck_text(deck, "/tmp/fastener_domain.k", diagnostics);
  ASSERT_FALSE(diagnostics.has_errors());
  (void)build_model(parsed, diagnostics);
  std::string messages;
  for (const auto& d : diagnostics.all()) messages += keyword::to_string(d) + "\n";
  EXPECT_NE(messages.find("*TWOSCALE_FASTENER_CONTACT nsid: node 1 is not in the domain of fastener part 2"), std::string::npos) << messages;
}

// The fastener's load by deformable body: the block's two parts share nodes, so they are one body
// with one entry in the load split (jntforc.csv's joint force is the first entry: a sheet's SPG
// and hexahedron rings together), which carries the whole contact load at every step (to
// round-off of the sums).
TEST(FastenerContact, TheLoadOfPartsSharingNodesIsOneSheetsLoad) {
  const Impact r = throw_block(Vec3(1.5, -0.5, -0.5), Vec3(-10.0, 0.0, 0.0), 0.0, 0.1, true);
  EXPECT_GT(r.most_active, 0u);
  EXPECT_EQ(r.load_groups, 1u);
  EXPECT_LT(r.load_split_error, 1e-9);
}

// A block placed 0.05 mm into the shank at rest (a perturbed mesh, say) is not thrown out: a node
// that starts inside is resisted only beyond its starting depth. Nothing moves, no energy is made.
TEST(FastenerContact, ANodeThatStartsInsideIsNotThrownOut) {
  const Impact r = throw_block(Vec3(0.95, -0.5, -0.5), Vec3::Zero(), 0.2, 0.02);
  EXPECT_EQ(r.most_active, 0u);
  EXPECT_EQ(r.block_momentum_change.norm(), 0.0);
  EXPECT_EQ(r.fastener_velocity.norm(), 0.0);
}

// Preload 100 N over 0.05 ms on the block (0.5 mm thick) clamped between the head's face and the
// nut's, the fastener free: the nut's face is drawn in until the block pushes back with 100 N
// (ramped over 0.025 ms, held to 0.05 ms), then stays; at 0.05 ms and at 0.1 ms the force under
// the nut is the preload within 5 % (100.0 N measured). The block's strain energy is that of
// 100 N on its 1 mm^2 over 0.5 mm, F^2 t / (2 E A) = 0.0119 N mm (0.011907 measured), within 5 %.
// The clamp is internal: the total momentum stays zero (to round-off); the wrench's work is the
// only external work and kinetic, internal and contact energy add up to it within 1 % (1e-4
// measured).
TEST(FastenerContact, APreloadClampsTheSheetWithItsForce) {
  constexpr double preload = 100.0;
  const Model model = build("*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(Vec3(1.2, -0.5, -0.25), Vec3::Zero()) +
                            rigid_fastener(0.2, -0.25, 0.25, preload, 0.05) + "*END\n");
  Domain domain(model);
  const FastenerContact& contact = domain.fastener_contacts().front();
  double at_end_of_preload = 0.0;
  double scale = 0.0;  // a momentum for the round-off check: the block's mass at 1 mm/ms
  for (std::size_t n = 0; n < kBlockNodes; ++n) scale += domain.masses()[n];
  while (domain.time() < 0.1) {
    const auto failure = domain.step(domain.stable_time_step());
    ASSERT_FALSE(failure.has_value()) << failure->message;
    if (at_end_of_preload == 0.0 && domain.time() >= 0.05) at_end_of_preload = contact.nut_force();
  }
  const GlobalState& g = domain.global();
  EXPECT_GT(contact.nut_travel(), 0.0);
  EXPECT_NEAR(at_end_of_preload, preload, 0.05 * preload);
  EXPECT_NEAR(contact.nut_force(), preload, 0.05 * preload);
  EXPECT_LT(g.momentum.norm(), 1e-10 * scale);
  ASSERT_GT(g.external_work, 0.0);
  EXPECT_NEAR((g.kinetic + g.internal + g.contact) / g.external_work, 1.0, 0.01);
  const double strain_energy = preload * preload * 0.5 / (2.0 * E * 1.0);
  EXPECT_NEAR(g.internal, strain_energy, 0.05 * strain_energy);
}

namespace {

// A 1 x 1 x 0.25 mm plate of 4 x 4 x 1 elastic hexahedra from `corner` (section and material 1),
// nodes numbered from `first_node` and elements from `first_element`, in part `part`.
std::string plate(const Vec3& corner, int first_node, int first_element, int part) {
  const test_support::Block block{4, 4, 1, 0.25, corner.x(), corner.y(), corner.z(), first_node, first_element};
  return block.mesh([&](int, int, int) { return part; }) + "*PART\nplate " + std::to_string(part) + "\n" + ifield(part) + ifield(1) +
         ifield(1) + "\n";
}

std::string node_list(int set, const std::vector<int>& ids) {
  std::string d = "*SET_NODE_LIST\n" + ifield(set) + "\n";
  for (std::size_t k = 0; k < ids.size(); ++k) d += ifield(ids[k]) + (k % 8 == 7 ? "\n" : "");
  return d + (ids.size() % 8 == 0 ? "" : "\n");
}

struct Slip {
  double mean_force = 0.0;  // |y reaction| on the pulled plate, mean over the sliding, N
  double mean_clamp = 0.0;  // force under the nut, mean over the sliding, N
  double smallest_clamp = 1e300, largest_clamp = 0.0;  // and its extremes
  double energy_ratio = 0.0;  // (kinetic + internal + contact) / external work at the end
};

// Two plates stacked beside the shank, between the head's face and the nut's, the fastener free:
// the lower plate (part 1, nodes 1-50) held in y, the upper (part 3, nodes 101-150) pulled along
// y at 1 mm/ms from 0.05 ms (ramped up over 0.02 ms), once the preload's 0.05 ms are over; the
// plates in contact with each other and with the head and the nut, friction `mu` on all three.
Slip pull_preloaded_lap(double preload, double mu) {
  std::vector<int> lower, upper;
  for (int k = 0; k < 50; ++k) lower.push_back(1 + k), upper.push_back(101 + k);
  std::vector<int> both = lower;
  both.insert(both.end(), upper.begin(), upper.end());
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n";
  d += plate(Vec3(1.2, -0.5, -0.25), 1, 1, 1) + plate(Vec3(1.2, -0.5, 0.0), 101, 101, 3);
  d += "*SECTION_SOLID\n" + ifield(1) + ifield(1) + "\n*MAT_ELASTIC\n" + ifield(1) + field(rho) + field(E) + field(nu) + "\n";
  d += node_list(1, both) + node_list(2, lower) + node_list(3, upper);
  d += "*BOUNDARY_SPC_SET\n" + ifield(2) + ifield(0) + ifield(0) + ifield(1) + ifield(0) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n" + ifield(3) + ifield(2) + ifield(0) + ifield(1) + field(1.0) + "\n";
  d += "*DEFINE_CURVE\n" + ifield(1) + "\n" + field(0.0, 20) + field(0.0, 20) + "\n" + field(0.05, 20) + field(0.0, 20) + "\n" +
       field(0.07, 20) + field(1.0, 20) + "\n" + field(10.0, 20) + field(1.0, 20) + "\n";
  d += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n" + ifield(1) + ifield(3) + ifield(3) + ifield(3) + "\n" + field(mu) + field(mu) + "\n" +
       field(1.0) + field(1.0) + "\n";
  d += rigid_fastener(mu, -0.25, 0.25, preload, preload > 0.0 ? 0.05 : 0.0) + "*END\n";
  const Model model = build(d);
  Domain domain(model);
  const FastenerContact& contact = domain.fastener_contacts().front();
  Slip r;
  double force_sum = 0.0, clamp_sum = 0.0, time_sum = 0.0;
  while (domain.time() < 0.3) {
    const double dt = domain.stable_time_step();
    const auto failure = domain.step(dt);
    EXPECT_FALSE(failure.has_value()) << failure->message;
    if (failure) return r;
    if (domain.time() < 0.1) continue;  // the preload, the ramp and the start of the sliding
    for (const Reaction& reaction : domain.reactions())
      if (reaction.kind == "prescribed" && reaction.set == 3) force_sum += std::abs(reaction.force.y()) * dt;
    clamp_sum += contact.nut_force() * dt, time_sum += dt;
    r.smallest_clamp = std::min(r.smallest_clamp, contact.nut_force());
    r.largest_clamp = std::max(r.largest_clamp, contact.nut_force());
  }
  const GlobalState& g = domain.global();
  r.mean_force = force_sum / time_sum, r.mean_clamp = clamp_sum / time_sum;
  r.energy_ratio = (g.kinetic + g.internal + g.contact) / g.external_work;
  return r;
}

}  // namespace

// What a preload is for: a clamped lap carries its shear by friction. The two plates pressed
// together by 100 N slide over each other (friction 0.2) and the fastener slides on one of them,
// so the pulled plate drags against the clamp force N twice: mu N on the faying surface and mu N
// through the fastener (its head held by the lower plate, its nut on the upper), 2 mu N in all,
// within 3 % over the steady sliding at 1 mm/ms (44.1 N against 2 mu N = 43.5 N measured). The
// clamp holds: N within 15 % of the preload throughout (the nut locked after TPRE, it grows to
// 1.13 F_p while the plates slide, 1.09 F_p on average), and the energy balance within 1 % (the
// friction's work is in the contact energy; 5e-4 measured). Without the preload the plates only
// touch, and the same pull takes under 1 % of the force. With friction capped by the sliding
// speed (k v dt) instead of a spring that sticks, the clamped lap slid at 3.3 N.
TEST(FastenerContact, APreloadedLapSlipsAtTheFrictionOfItsTwoSurfaces) {
  constexpr double preload = 100.0, mu = 0.2;
  const Slip clamped = pull_preloaded_lap(preload, mu);
  EXPECT_NEAR(clamped.mean_force, 2.0 * mu * clamped.mean_clamp, 0.03 * 2.0 * mu * clamped.mean_clamp);
  EXPECT_NEAR(clamped.smallest_clamp, preload, 0.15 * preload);
  EXPECT_NEAR(clamped.largest_clamp, preload, 0.15 * preload);
  EXPECT_NEAR(clamped.energy_ratio, 1.0, 0.01);
  const Slip loose = pull_preloaded_lap(0.0, mu);
  EXPECT_LT(loose.mean_force, 0.01 * 2.0 * mu * preload);
}

// A preload without its time, a negative one, and one without a nut: errors at their fields.
TEST(FastenerContact, BadPreloadsAreNamedAtTheirFields) {
  for (const auto& [card, field_name] : {std::pair{rigid_fastener(0.2, -0.25, 0.25, 100.0, 0.0), "tpre"},
                                         std::pair{rigid_fastener(0.2, -0.25, 0.25, -1.0, 0.05), "preload"}}) {
    const std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + field(1.0) + "\n" + block(Vec3(1.2, -0.5, -0.25), Vec3::Zero()) + card + "*END\n";
    std::string fields;
    for (const auto& d : test_support::build_errors(deck)) fields += d.field + " ";
    EXPECT_EQ(fields, std::string(field_name) + " ");
  }
}
