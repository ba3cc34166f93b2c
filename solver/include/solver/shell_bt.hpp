#pragma once
// The Belytschko-Lin-Tsay shell (LS-DYNA ELFORM = 2): four nodes, one in-plane integration point,
// Mindlin kinematics in a co-rotational frame, NIP points through the thickness, and the
// Belytschko-Tsay hourglass control in its viscous or stiffness form. One element at a time; the
// domain loops over them.
//
// Units: consistent (e.g. mm, ms, g, N, MPa). Forces and moments returned are internal forces:
// the equation of motion is M a = f_external - f_internal.

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "solver/hourglass.hpp"
#include "solver/material.hpp"

namespace solver {

using Vec3 = Eigen::Vector3d;

enum class ThicknessRule { gauss, lobatto };

/// Through-thickness points: coordinates zeta in [-1, 1] and weights summing to 2.
struct ThicknessPoints {
  std::vector<double> zeta, weight;
};
/// Gauss for 1..10 points, Lobatto for 3..5 (LS-DYNA's *CONTROL_SHELL INTGRD = 1).
/// Returns empty vectors for a count the rule does not have.
ThicknessPoints thickness_points(int n_points, ThicknessRule rule);

/// The shell's hourglass resistance for a section's QM (hourglass.hpp):
///  - stiffness: the Belytschko-Tsay resultants Q += C q_dot dt with r = QM / 10 (QM 0.1 -> 0.01);
///  - viscous: Q = c q_dot with c = QM sqrt(C(r = 1) m), QM times the critical damping each mode
///    would have under the full-stiffness coefficient (m: the nodal mass rho t A / 4, or its
///    rotary inertia m t^2 / 12 for the bending modes). For the membrane mode of a square element
///    this is c = QM rho c_0 t sqrt(A) / 4, the Flanagan-Belytschko viscous form with V^(2/3)
///    read as t sqrt(A).
struct ShellSection {
  double thickness = 0.0;
  double shear_factor = 5.0 / 6.0;  ///< SHRF: multiplies the transverse shear resultants
  ThicknessPoints points;
  Hourglass hourglass;
  bool update_thickness = false;  ///< thin and thicken with the thickness strain (LS-DYNA ISTUPD)
};

/// What an element carries from cycle to cycle.
struct ShellElementState {
  std::vector<ShellPointState> points;       ///< one per thickness point
  std::array<double, 2> transverse_shear{};  ///< sigma_xz, sigma_yz (elastic, constant through t)
  std::array<double, 5> hourglass{};         ///< Q: bending x, y; transverse w; membrane x, y (stiffness form)
  double thickness = 0.0;                    ///< current (updated from the thickness strain)
  /// The thickness strain's change per unit zeta (its slope from the mid-surface to the top
  /// surface, zeta = 1), summed over the cycles: a bent plane-stress shell thins on its
  /// stretched side and thickens on the other. The coupling moves its points' offsets with it.
  double thickness_strain_slope = 0.0;
};

ShellElementState initial_state(const ShellSection& section);

/// Nodal coordinates (current), translational and angular velocities (at mid-step), global frame.
struct ShellNodes {
  std::array<Vec3, 4> x, v, w;
};

struct ShellForces {
  std::array<Vec3, 4> force, moment;  ///< internal, global frame
  double internal_power = 0.0;        ///< stress power of the step (including hourglass)
  double hourglass_power = 0.0;       ///< the hourglass part
  double area = 0.0;                  ///< mid-surface area; <= 0 means the element inverted
};

/// Advances the element over `dt` with the given velocities and returns its internal forces.
/// Precondition: the four nodes are distinct, or N3 = N4 (a triangle). An inverted element
/// (area <= 0) is reported through `forces.area` and its state is left unchanged.
void shell_bt_forces(const ShellNodes& nodes, double dt, const MaterialLaw& law, const ShellSection& section,
                     ShellElementState& state, ShellForces& forces);

/// The element's stable time step: L_s / c with c = sqrt(E / (rho (1 - nu^2))) and
/// L_s = (1 + beta) A / (longest side), beta = 1 for triangles, 0 for quads (LS-DYNA ISDO = 0).
double shell_bt_time_step(const std::array<Vec3, 4>& x, const MaterialLaw& law);

/// Mid-surface area of the (possibly warped) quadrilateral, from the diagonals' cross product.
double shell_area(const std::array<Vec3, 4>& x);

}  // namespace solver
