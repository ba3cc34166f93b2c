#pragma once
// Materials of the shell integration points: plane stress (sigma_33 = 0), stresses in the shell's
// co-rotational frame. One value type per material card, each with a pure update function that a
// test can drive without a mesh.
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

using ShellMaterial = std::variant<ElasticMaterial, PlasticKinematicMaterial, PiecewiseLinearMaterial>;

double density(const ShellMaterial& material);
double young_modulus(const ShellMaterial& material);
double poisson_ratio(const ShellMaterial& material);

/// The constants of one material's plane-stress update, derived once per material so that the
/// loop over integration points does no divisions. It views the material's yield curve: the
/// material must outlive the law.
struct PlaneStressLaw {
  double density = 0.0, young = 0.0, poisson = 0.0, shear_modulus = 0.0;
  bool elastic = true;         ///< *MAT_ELASTIC: no yield check at all
  double plane_modulus = 0.0;  ///< E / (1 - nu^2)
  double plate_wave_speed = 0.0;  ///< sqrt(E / (rho (1 - nu^2))), for the time step
  double thickness_ratio = 0.0;  ///< -nu / (1 - nu): elastic d_zz per (d_xx + d_yy)
  // J2 plasticity (MAT_003, MAT_024): Lame lambda, kinematic modulus H_k, the isotropic yield
  // stress against effective plastic strain: a curve when `curve_points` > 0, otherwise linear.
  double lambda = 0.0, kinematic = 0.0;
  const double* curve_strain = nullptr;
  const double* curve_stress = nullptr;
  std::size_t curve_points = 0;
  double initial_yield = 0.0, linear_hardening = 0.0;
  double sigma_zz_tolerance = 0.0;  ///< |sigma_zz| accepted as zero by the plastic iteration
};

/// Precondition: the material's constants are valid (E > 0, 0 <= nu < 0.5, 0 <= tangent < E,
/// 0 <= beta <= 1, a yield curve with strains increasing from 0).
PlaneStressLaw plane_stress_law(const ShellMaterial& material);

/// Advances `state` by the in-plane strain increment (d_xx, d_yy, d_xy tensor components) under
/// plane stress. Returns the thickness strain increment d_zz that keeps sigma_zz = 0 (for the
/// thickness update).
double update_plane_stress(const PlaneStressLaw& law, const std::array<double, 3>& strain_increment,
                           ShellPointState& state);

/// The same for a single call (tests, tools): derives the law first.
inline double update_plane_stress(const ShellMaterial& material, const std::array<double, 3>& strain_increment,
                                  ShellPointState& state) {
  return update_plane_stress(plane_stress_law(material), strain_increment, state);
}

}  // namespace solver
