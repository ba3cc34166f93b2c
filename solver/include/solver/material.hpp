#pragma once
// Materials of the integration points: one value type per material card, the constants derived
// from it once (MaterialLaw), and pure updates that a test can drive without a mesh: plane stress
// (sigma_33 = 0) for shells, in the shell's co-rotational frame, and the full 3D update for solids.
//
// Units: any consistent system (stress in force/length^2). Strains are tensor components
// (eps_xy = gamma_xy / 2).

#include <array>
#include <cstddef>
#include <variant>
#include <vector>

namespace solver {

/// State of one through-thickness integration point: in-plane stress (xx, yy, xy), the back
/// stress of kinematic hardening (deviatoric, full 3D: xx, yy, zz, xy), effective plastic strain.
struct ShellPointState {
  std::array<double, 3> stress{};      ///< sigma_xx, sigma_yy, sigma_xy
  std::array<double, 4> back_stress{};  ///< alpha_xx, alpha_yy, alpha_zz, alpha_xy (trace zero)
  double plastic_strain = 0.0;
};

/// State of one solid integration point: stress and back stress (xx, yy, zz, xy, yz, zx; the
/// back stress deviatoric), effective plastic strain.
struct SolidPointState {
  std::array<double, 6> stress{};
  std::array<double, 6> back_stress{};
  double plastic_strain = 0.0;
};

/// *MAT_ELASTIC: isotropic, linear.
struct ElasticMaterial {
  double density = 0.0, young = 0.0, poisson = 0.0;
};

/// *MAT_PLASTIC_KINEMATIC: bilinear (yield `yield_stress`, tangent modulus `tangent`), hardening
/// mixed by `beta` (0 kinematic, 1 isotropic).
struct PlasticKinematicMaterial {
  double density = 0.0, young = 0.0, poisson = 0.0;
  double yield_stress = 0.0, tangent = 0.0, beta = 0.0;
};

/// *MAT_PIECEWISE_LINEAR_PLASTICITY: isotropic hardening along a yield curve, yield stress against
/// effective plastic strain, piecewise linear and extended along its last segment. Precondition:
/// at least one point, strains increasing from 0.
struct PiecewiseLinearMaterial {
  double density = 0.0, young = 0.0, poisson = 0.0;
  std::vector<double> plastic_strain, yield_stress;
};

using Material = std::variant<ElasticMaterial, PlasticKinematicMaterial, PiecewiseLinearMaterial>;

double density(const Material& material);
double young_modulus(const Material& material);
double poisson_ratio(const Material& material);

/// The constants of one material's updates, derived once per material so that the loop over
/// integration points does no divisions. It holds its own copy of the yield curve.
struct MaterialLaw {
  double density = 0.0, young = 0.0, poisson = 0.0, shear_modulus = 0.0;
  bool elastic = true;         ///< *MAT_ELASTIC: no yield check at all
  double plane_modulus = 0.0;  ///< E / (1 - nu^2)
  double plate_wave_speed = 0.0;  ///< sqrt(E / (rho (1 - nu^2))), for the shell time step
  double dilatational_wave_speed = 0.0;  ///< sqrt((lambda + 2 G) / rho), for the solid time step
  double thickness_ratio = 0.0;  ///< -nu / (1 - nu): elastic d_zz per (d_xx + d_yy)
  // J2 plasticity (MAT_003, MAT_024): Lame lambda, kinematic modulus H_k, the isotropic yield
  // stress against effective plastic strain: a curve when one is given, otherwise linear.
  double lambda = 0.0, kinematic = 0.0;
  std::vector<double> curve_strain, curve_stress;
  double initial_yield = 0.0, linear_hardening = 0.0;
  double sigma_zz_tolerance = 0.0;  ///< |sigma_zz| accepted as zero by the plastic iteration
};

/// Precondition: the material's constants are valid (E > 0, 0 <= nu < 0.5, 0 <= tangent < E,
/// 0 <= beta <= 1, a yield curve with strains increasing from 0).
MaterialLaw material_law(const Material& material);

/// Advances `state` by the in-plane strain increment (d_xx, d_yy, d_xy tensor components) under
/// plane stress. Returns the thickness strain increment d_zz that keeps sigma_zz = 0 (for the
/// thickness update).
double update_plane_stress(const MaterialLaw& law, const std::array<double, 3>& strain_increment,
                           ShellPointState& state);

/// Advances a solid point by the strain increment (tensor components xx, yy, zz, xy, yz, zx) with
/// the 3D radial return: J2 with the isotropic yield curve and linear kinematic hardening,
/// exact within a segment of the curve. The caller has already rotated the stress and back
/// stress to the end of the step (the Jaumann terms).
void update_solid(const MaterialLaw& law, const std::array<double, 6>& strain_increment, SolidPointState& state);

/// The same for a single call (tests, tools): derives the law first.
inline double update_plane_stress(const Material& material, const std::array<double, 3>& strain_increment,
                                  ShellPointState& state) {
  return update_plane_stress(material_law(material), strain_increment, state);
}

}  // namespace solver
