#pragma once
// The eight-node hexahedron with one integration point (LS-DYNA *SECTION_SOLID ELFORM = 1):
// Flanagan-Belytschko uniform strain (the mean of the strain rate over the element, exact for a
// linear velocity field on any trilinear hexahedron), the Jaumann rate of Cauchy stress, the 3D
// material update, and Flanagan-Belytschko hourglass control in its viscous or stiffness form.
// One element at a time; a domain loops over them.
//
// Node order as *ELEMENT_SOLID: 1-4 one face, 5-8 the opposite face, 5 above 1 and so on.
// Units: consistent (e.g. mm, ms, g, N, MPa). Forces returned are internal forces: the equation
// of motion is M a = f_external - f_internal.

#include <array>

#include <Eigen/Core>

#include "solver/hourglass.hpp"
#include "solver/material.hpp"

namespace solver {

using Vec3 = Eigen::Vector3d;

/// *SECTION_SOLID ELFORM = 1 with the part's hourglass control.
struct SolidSection {
  Hourglass hourglass;
  /// Bulk viscosity (*CONTROL_BULK_VISCOSITY): in compression the pressure gains
  /// q = rho l (Q1 l e_kk^2 - Q2 c e_kk), l = V^(1/3), e_kk the volumetric strain rate.
  double bulk_quadratic = 1.5, bulk_linear = 0.06;  ///< Q1, Q2 (LS-DYNA's defaults)
};

/// What a hexahedron carries from cycle to cycle.
struct HexState {
  SolidPointState point;                ///< stress, back stress, plastic strain at the centre
  double volumetric_rate = 0.0;         ///< e_kk of the last step (for the step with bulk viscosity)
  /// Stiffness form: the resultant of each of the 4 modes (Eigen vectors need explicit zeros).
  std::array<Vec3, 4> hourglass = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};

/// Nodal coordinates (current) and velocities (at mid-step).
struct HexNodes {
  std::array<Vec3, 8> x, v;
};

struct HexForces {
  std::array<Vec3, 8> force;     ///< internal
  double internal_power = 0.0;   ///< work of the stress over the step (including hourglass)
  double hourglass_power = 0.0;  ///< the hourglass part
  double volume = 0.0;           ///< <= 0 means the element inverted
};

/// dV/dx_I for the current shape: V = sum_I x_I . b_I / 3, and b_I / V is the mean gradient of
/// node I's shape function over the element (Flanagan-Belytschko).
std::array<Vec3, 8> hex_volume_gradient(const std::array<Vec3, 8>& x);
double hex_volume(const std::array<Vec3, 8>& x);

/// The four hourglass shape vectors gamma_alpha of Flanagan and Belytschko for this shape: the
/// base vectors Gamma_alpha made orthogonal to every linear field on the element.
std::array<std::array<double, 8>, 4> hex_hourglass_vectors(const std::array<Vec3, 8>& x);

/// The symmetric tensor of the components (xx, yy, zz, xy, yz, zx).
Eigen::Matrix3d symmetric_tensor(const std::array<double, 6>& components);

/// One solid point over `dt` under the velocity gradient `L`: the stress and back stress turn
/// with the spin (Jaumann rate), then the 3D return takes the strain increment sym(L) dt.
/// Returns the stress work per unit volume over the step (midpoint stress; the spin does no
/// work). The update of the hexahedron's point and of an MC-SPG particle.
double jaumann_update(const MaterialLaw& law, const Eigen::Matrix3d& L, double dt, SolidPointState& point);

/// Advances the element over `dt` and returns its internal forces. Hourglass resistance:
///  - viscous: f_I = a sum_alpha (sum_J v_J gamma_alpha,J) gamma_alpha,I with
///    a = QM rho c V^(2/3) / 4 (c the dilatational wave speed), LS-DYNA's IHQ 1-3;
///  - stiffness: Q_alpha += k dt (sum_J v_J gamma_alpha,J), f_I = sum_alpha Q_alpha gamma_alpha,I,
///    k = QM (lambda + 2 mu) (sum_I b_I . b_I) / (8 V), IHQ 4-5.
/// Precondition: a non-degenerate hexahedron. An inverted element (V <= 0) is reported through
/// `forces.volume` and its state is left unchanged.
void hex_forces(const HexNodes& nodes, double dt, const MaterialLaw& law, const SolidSection& section, HexState& state,
                HexForces& forces);

/// The stable step: l / (Q + sqrt(Q^2 + c^2)) with l = V / (largest face area), c = sqrt((lambda
/// + 2 mu) / rho) and the bulk viscosity's Q = Q2 c + Q1 l |e_kk| in compression (LS-DYNA's form;
/// Q1 = Q2 = 0 gives l / c). `volume` is the element's volume (hex_volume, or the one the last
/// force evaluation found: computing it is most of the cost).
double hex_time_step(const std::array<Vec3, 8>& x, double volume, const MaterialLaw& law, const SolidSection& section,
                     double volumetric_rate);
/// Without bulk viscosity: l / c.
double hex_time_step(const std::array<Vec3, 8>& x, const MaterialLaw& law);

}  // namespace solver
