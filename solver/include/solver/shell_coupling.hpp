#pragma once
// The immersed coupling of a meso domain to macro shells (paper Section 3.1, Eqs. 29-33): every
// coupling point p of the meso model is slaved to a point of its host shell element,
//   x_p = sum_a N_a(xi_p, eta_p) x_a + b_p + d_p,
// with d_p its offset from the host's mid-surface and, with IROT = 1, b_p the mid-surface's bow
// off the flat facet between the host's nodes (b_p' = sum_a N_a P w_a x (chord - x_a) / 2 +
// w x b_p, P w_a the nodes' bending rotation rates: exact for a quadratic mid-surface; the
// facet alone puts a transverse shear as large as the bending strain at the rim). IROT = 1
// (Eqs. 31-32): d_p turns with the
// interpolated angular velocity of the host's nodes, and with ITHK = 1 its length follows the
// host's thickness strain at the point's height (Eq. 31's update along the normal: a plane-stress
// shell thins, and in bending thins on one side and thickens on the other, as the meso solid
// does). IROT = 0 (Eqs. 29-30):
// d_p stays as it was. The transpose carries the meso model's impulses back (Eq. 33):
//   J_a += N_a J_p,   H_a += N_a [(b_p + d_p) x J_p + P (chord - x_a) x J_p / 2]   (H only with IROT = 1),
// so that linear momentum is kept exactly and the exchange does no work of its own:
// sum_a (J_a . v_a + H_a . w_a) = sum_p J_p . v_p for v_p = sum_a N_a (v_a + w_a x d_p).
// The points' mass, and the rotary inertia of their offsets, move to the host nodes (a slaved
// point that keeps its mass on the meso side would load the shells with stiffness and no mass).
//
// Units: the model's. Ownership: a coupling owns its points and borrows nothing.

#include <array>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/two_scale_model.hpp"

namespace solver {

class Domain;

/// A coupling that cannot be set up: points without a host, named (an input error, exit 2).
class CouplingSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One slaved meso node and where it sits on its host.
struct CouplingPoint {
  int node = -1;                 ///< in the meso domain's model
  int host = -1;                 ///< shell element in the macro domain's model
  double xi = 0.0, eta = 0.0;    ///< host coordinates of its mid-surface point, in [-1, 1]
  std::array<double, 4> weight{};  ///< N_a(xi, eta) for the host's four nodes
  double zeta = 0.0;             ///< signed distance from the mid-surface at set-up (along the host normal)
  Vec3 director = Vec3::Zero();  ///< unit offset direction, turned with the shell
};

class ShellCoupling {
 public:
  /// Finds the points (the definition's node set, or the nodes of the meso hexahedra's lateral
  /// boundary faces that lie within a host's thickness) and their hosts by closest-point
  /// projection onto the bilinear mid-surfaces of the definition's shell parts. A point is
  /// accepted when its projection falls inside an element and it lies within half the host's
  /// thickness plus the tolerance. Throws CouplingSetupError naming the points that find none.
  ShellCoupling(const ShellCouplingDefinition& definition, const TwoScaleModel& split);

  [[nodiscard]] const std::vector<CouplingPoint>& points() const { return points_; }
  [[nodiscard]] std::int64_t id() const { return id_; }
  [[nodiscard]] int domain() const { return domain_; }
  /// The points' nodes in the meso model, in points() order (for Domain::drive_nodes).
  [[nodiscard]] std::vector<int> meso_nodes() const;

  /// The stiffness the points bring to their host nodes (a Gershgorin bound, force per length):
  /// each point's k_p = sum over its hexahedra of (m_e / 8) (2 / dt_e)^2, the stiffness that makes
  /// a node of the element critical at the element's step, spread as N_a k_p. Added to
  /// `stiffness`, per node of the macro model.
  void add_host_stiffness(std::vector<double>& stiffness) const;

  /// At set-up: moves the points' masses (`point_mass`, in points() order, as drive_nodes
  /// returned them) to the host nodes of `macro`, with the rotary inertia of their offsets.
  void move_mass(std::span<const double> point_mass, Domain& macro) const;

  /// At the start of a meso window of length `window`, with the macro domain already at the
  /// window's end (positions x^{n+1}, angular velocities w^{n+1/2}, thickness): turns the
  /// offsets, and writes for each point the constant velocity that carries it from where the
  /// meso domain has it now (`point_x`, in points() order) to its slaved place at the window's
  /// end: no drift between the scales, whatever the number of substeps.
  void drive(const Domain& macro, double window, std::span<const Vec3> point_x, std::span<Vec3> velocity);

  /// At the end of a window: the impulses the meso domain put on the points over it
  /// (`point_impulse`, in points() order), gathered to the host nodes of `macro` for its next step.
  void gather(std::span<const Vec3> point_impulse, Domain& macro) const;

 private:
  std::int64_t id_ = 0;
  int domain_ = -1;
  bool offsets_ = true, follow_thickness_ = true;
  std::vector<std::array<int, 4>> host_nodes_;  // per point: its host's nodes in the macro model
  std::vector<double> host_thickness_;          // per point: its host's thickness at set-up
  std::vector<CouplingPoint> points_;
  std::vector<double> point_stiffness_;         // per point: k_p
  std::vector<Vec3> offset_;                     // per point: d_p at the last window's end
  std::vector<double> last_thickness_;           // per point: its host's thickness at the last window's start
  std::vector<double> last_slope_;               // per point: its host's thickness strain slope then
  std::vector<Vec3> bow_;                        // per point: its mid-surface point's distance from the host's flat facet
  double last_window_ = 0.0;
};

}  // namespace solver
