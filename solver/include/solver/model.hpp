#pragma once
// The model: everything a run needs, built once from a deck, validated completely, then frozen
// into flat arrays (indices, not ids). Ids are kept only to name things in messages and output.
//
// Units: those of the deck (consistent system). Ownership: the Model owns all its arrays.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/shell_bt.hpp"
#include "solver/solid_hex.hpp"
#include "solver/material.hpp"
#include "solver/spg_section.hpp"

namespace solver {

/// *DEFINE_CURVE: abscissa and ordinate with SFA/SFO/OFFA/OFFO applied. Linear between points;
/// beyond the ends the first and last segments are extended, as LS-DYNA does.
struct Curve {
  std::int64_t id = 0;
  std::vector<double> abscissa, ordinate;
  [[nodiscard]] double value(double x) const;
};

struct Part {
  std::int64_t id = 0;
  std::string heading;
  int section = -1;        ///< shell parts: index into Model::sections
  int solid_section = -1;  ///< solid parts: index into Model::solid_sections
  int material = -1;       ///< index into Model::materials
  int spg_section = -1;    ///< ELFORM 47: index into Model::spg_sections (its nodes are particles)
};

/// *BOUNDARY_PRESCRIBED_MOTION_NODE/SET on translational or rotational DOFs.
struct PrescribedMotion {
  enum class Quantity { velocity, acceleration, displacement };
  std::vector<int> nodes;      ///< node indices
  int component = 0;           ///< 0..2 translation x, y, z; 3..5 rotation about x, y, z
  Quantity quantity = Quantity::velocity;
  int curve = -1;              ///< index into Model::curves
  double scale = 1.0;
  double birth = 0.0, death = 1e28;
  std::int64_t set_id = 0;     ///< node set id (node id for the _NODE form, part id for _RIGID), for bndout.csv
  bool from_set = false;
  int rigid_body = -1;         ///< _RIGID: index into Model::rigid_bodies (and `nodes` is empty)
};

/// *CONTACT_AUTOMATIC_SINGLE_SURFACE between the shells of a set of parts, or
/// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE between two sets (surface_contact.hpp).
struct ContactDefinition {
  std::vector<int> parts;           ///< part indices; every part when the deck gives SSID = 0
  /// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE: the second surface's part indices (MSID), each side's
  /// nodes against the other's shells and solid faces; empty: single surface (shells only).
  std::vector<int> second_parts;
  double static_friction = 0.0, dynamic_friction = 0.0, decay = 0.0;  ///< FS, FD, DC
  double penalty_scale = 1.0;       ///< SFS x SOFSCL / 0.1: multiplies the soft-constraint stiffness
  double thickness_scale = 1.0;     ///< SFST: multiplies the shell thickness used for the offsets
  double thickness = 0.0;           ///< SST: when > 0, the contact thickness of every shell
  double birth = 0.0, death = 1e20;
};

/// *TWOSCALE_FASTENER_CONTACT: the nodes of a set against the analytic shape of a rigid fastener
/// (fastener_contact.hpp). The shape is given in the deck's frame at the start and moves with its
/// rigid body: along the axis from `point` (unit `axis`, from the head towards the nut) the shank,
/// a cylinder of `shank_radius` from `shank_start` to `shank_end`; the head, of `head_radius`,
/// from `shank_start` to its bearing face at `head_face`; the nut, of `nut_radius`, from its
/// bearing face at `nut_face` to `shank_end` (a radius of 0: none). Lengths in the deck's unit.
struct FastenerContactDefinition {
  int rigid_body = -1;     ///< index into Model::rigid_bodies
  std::vector<int> nodes;  ///< sorted node indices that can touch it
  double friction = 0.2;   ///< Coulomb coefficient
  double penalty_scale = 1.0;  ///< multiplies the soft-constraint stiffness 0.1 m / dt^2
  Vec3 point = Vec3::Zero(), axis = Vec3::UnitZ();
  double shank_radius = 0.0, shank_start = 0.0, shank_end = 0.0;
  double head_radius = 0.0, head_face = 0.0, nut_radius = 0.0, nut_face = 0.0;
  /// The rim of the head's and the nut's bearing faces rounded to this radius (a quarter torus
  /// in place of the sharp edge; 0: sharp). At most the smaller of the two radii and their heights.
  double edge_radius = 0.0;
  /// Bolt preload: the nut's bearing face is drawn towards the head until it presses the sheets
  /// with `preload` (force), reached over the first half of `preload_time` and held to its end;
  /// from then on the fastener is rigid again (0: none).
  double preload = 0.0, preload_time = 0.0;
};

/// A rigid body: the nodes of *MAT_RIGID parts' elements and their *CONSTRAINED_EXTRA_NODES, or
/// the node set of a *CONSTRAINED_NODAL_RIGID_BODY. Its elements compute no forces; its mass and
/// inertia are those of its nodes.
struct RigidBodyDefinition {
  std::int64_t id = 0;     ///< the part id (PID of a nodal rigid body)
  std::vector<int> nodes;  ///< sorted node indices
  std::uint8_t fixed = 0;  ///< *MAT_RIGID CMO = 1: bits 0..2 translations, 3..5 rotations (global)
};

/// *TWOSCALE_MESO_DOMAIN: the parts of one meso-scale model (a joint, a coupon's centre),
/// advanced at its own time step between the synchronisation points of the macro model.
struct MesoDomainDefinition {
  std::int64_t id = 0;
  std::vector<int> parts;        ///< part indices (solid, SPG and rigid parts)
  double time_step_scale = 0.0;  ///< TSSFM for this domain; 0: *CONTROL_TWOSCALE's, else TSSFAC
  int rank = 0;                  ///< MPI rank asked for (0: automatic)
};

/// *TWOSCALE_COUPLING_SHELL: a meso domain immersed in shells (paper Eqs. 29-33). Each coupling
/// point follows the mid-surface point of its host shell plus its offset along the director.
struct ShellCouplingDefinition {
  std::int64_t id = 0;
  int domain = -1;                ///< index into Model::meso_domains
  std::vector<int> shell_parts;   ///< part indices of the host shells
  std::vector<int> nodes;         ///< node indices of the coupling points; empty: found automatically
  double tolerance = 0.0;         ///< largest distance of a point from its host outside half the thickness (length); 0: 0.1 x thickness
  bool offsets = true;            ///< IROT = 1: offsets along the director that turns with the shell (Eqs. 31-32)
  bool follow_thickness = true;   ///< ITHK = 1: offsets scale with the host's thickness (plane stress in both scales)
  std::string where;              ///< "file:line" of the keyword, for errors found when the coupling is set up
};

/// *CONTROL_TWOSCALE: subcycling of the meso domains.
struct TwoScaleControl {
  double meso_time_step_scale = 0.0;  ///< TSSFM; 0: the deck's TSSFAC
  int most_substeps = 1000;           ///< NSMAX: the macro step is at most this many meso steps
  int fixed_substeps = 0;             ///< NSFIX > 0: exactly this many substeps per macro step
  int distribution = 0;               ///< DIST: 0 by cost, 1 round robin over the ranks
  /// MSFAC > 0: a meso domain's particles get mass where their step would fall below MSFAC
  /// times the particles' step at the start (torn particles), within MSMAX of the domain's mass.
  double particle_step_floor = 0.0;
  double particle_mass_budget = 0.05;  ///< MSMAX, a fraction of each meso domain's mass
};

struct OutputRequests {
  double glstat = 0.0, nodout = 0.0, bndout = 0.0, d3plot = 0.0;  ///< intervals; 0 = not asked
  std::vector<int> history_nodes;                                 ///< node indices for nodout.csv
};

struct Model {
  std::string title;
  // Nodes.
  std::vector<std::int64_t> node_id;
  std::vector<Vec3> position;           ///< initial coordinates
  std::vector<std::uint8_t> fixed;      ///< SPC: bit k fixes DOF k (0..2 translations, 3..5 rotations)
  std::vector<Vec3> initial_velocity, initial_angular_velocity;
  // Shells.
  std::vector<std::int64_t> shell_id;
  std::vector<std::array<int, 4>> shell_nodes;  ///< node indices; N3 = N4 for triangles
  std::vector<int> shell_part;                  ///< part index
  std::vector<double> shell_thickness;          ///< initial thickness
  // Solids: eight-node hexahedra (*ELEMENT_SOLID node order).
  std::vector<std::int64_t> solid_id;
  std::vector<std::array<int, 8>> solid_nodes;  ///< node indices
  std::vector<int> solid_part;                  ///< part index
  // Properties.
  std::vector<Part> parts;
  std::vector<ShellSection> sections;
  std::vector<std::int64_t> section_id;
  std::vector<SolidSection> solid_sections;
  std::vector<std::int64_t> solid_section_id;
  std::vector<SpgSection> spg_sections;
  std::vector<Material> materials;
  std::vector<std::int64_t> material_id;
  std::vector<Curve> curves;
  std::vector<std::uint8_t> material_rigid;     ///< per material: 1 for *MAT_RIGID
  std::vector<RigidBodyDefinition> rigid_bodies;
  std::vector<PrescribedMotion> prescribed;
  std::vector<ContactDefinition> contacts;
  std::vector<FastenerContactDefinition> fastener_contacts;
  // Two scales (empty for a single-scale deck).
  std::vector<MesoDomainDefinition> meso_domains;
  std::vector<ShellCouplingDefinition> shell_couplings;
  TwoScaleControl two_scale;
  // Controls.
  double end_time = 0.0;
  std::int64_t end_cycle = 0;   ///< 0: none
  double time_step_scale = 0.9; ///< TSSFAC
  bool thickness_update = false;  ///< *CONTROL_SHELL ISTUPD >= 1: shells thin and thicken with the strain
  /// DT2MS: 0 none; < 0 mass is added to the elements whose step would fall below |DT2MS| (the
  /// run's step is then at least TSSFAC |DT2MS|); > 0 every element is scaled to the step DT2MS
  /// at the start (mass added or removed), and mass is added later where it would fall below.
  double mass_scaling_step = 0.0;
  OutputRequests output;

  [[nodiscard]] std::size_t n_nodes() const { return node_id.size(); }
  [[nodiscard]] std::size_t n_shells() const { return shell_id.size(); }
  [[nodiscard]] std::size_t n_solids() const { return solid_id.size(); }
};

}  // namespace solver
