// Model builder: curves and materials. *DEFINE_CURVE (and Curve::value), *MAT_ELASTIC,
// *MAT_PLASTIC_KINEMATIC, *MAT_PIECEWISE_LINEAR_PLASTICITY with its yield curve (LCSS curves are
// resolved once every curve is read) and *MAT_RIGID with its global constraints.

#include <algorithm>
#include <sstream>
#include <variant>

#include "builder.hpp"

namespace solver {

double Curve::value(double x) const {
  const std::size_t n = abscissa.size();
  if (n == 0) return 0.0;
  if (n == 1) return ordinate[0];
  std::size_t i = static_cast<std::size_t>(std::upper_bound(abscissa.begin(), abscissa.end(), x) - abscissa.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1);  // the segment [i-1, i]; end segments extend outward
  const double f = (x - abscissa[i - 1]) / (abscissa[i] - abscissa[i - 1]);
  return ordinate[i - 1] + f * (ordinate[i] - ordinate[i - 1]);
}

namespace detail {

void Builder::curve(const KeywordBlock& b) {
  const CardRecord* head = main_card(b);
  Curve curve;
  curve.id = head->integer("lcid");
  const double sfa = head->real("sfa") == 0.0 ? 1.0 : head->real("sfa");
  const double sfo = head->real("sfo") == 0.0 ? 1.0 : head->real("sfo");
  for (const CardRecord& c : b.cards) {
    if (c.schema().field_index("a1") < 0) continue;
    curve.abscissa.push_back(sfa * (c.real("a1") + head->real("offa")));
    curve.ordinate.push_back(sfo * (c.real("o1") + head->real("offo")));
  }
  if (curve.abscissa.size() < 2) error(b, *head, "lcid", "a curve needs at least two points");
  for (std::size_t i = 1; i < curve.abscissa.size(); ++i)
    if (!(curve.abscissa[i] > curve.abscissa[i - 1])) {
      error(b, *head, "a1", "abscissa values must increase (point " + std::to_string(i + 1) + ")");
      break;
    }
  if (!curve_index_.emplace(curve.id, static_cast<int>(model_.curves.size())).second)
    error(b, *head, "lcid", "curve " + std::to_string(curve.id) + " is defined twice");
  model_.curves.push_back(std::move(curve));
}

void Builder::material(const KeywordBlock& b) {
  const CardRecord& c = *main_card(b);
  const double rho = c.real("ro"), E = c.real("e"), nu = c.real("pr");
  if (!(rho > 0.0)) error(b, c, "ro", "density must be positive");
  if (!(E > 0.0)) error(b, c, "e", "Young's modulus must be positive");
  if (!(nu >= 0.0 && nu < 0.5)) error(b, c, "pr", "Poisson's ratio must be in [0, 0.5)");
  Material m = ElasticMaterial{rho, E, nu};
  if (b.resolved.schema->name == "MAT_PLASTIC_KINEMATIC") {
    PlasticKinematicMaterial p{rho, E, nu, c.real("sigy"), c.real("etan"), c.real("beta")};
    if (!(p.yield_stress > 0.0)) error(b, c, "sigy", "yield stress must be positive");
    if (!(p.tangent >= 0.0 && p.tangent < E)) error(b, c, "etan", "tangent modulus must be in [0, E)");
    if (!(p.beta >= 0.0 && p.beta <= 1.0)) error(b, c, "beta", "BETA must be in [0, 1]");
    for (const CardRecord& card : b.cards) {
      if (card.schema().field_index("src") < 0) continue;
      if (card.real("src") != 0.0 || card.real("srp") != 0.0)
        error(b, card, "src", "strain-rate effects (SRC, SRP) are not supported yet");
      if (card.real("fs") != 0.0) error(b, card, "fs", "failure strain (FS) is not supported yet");
    }
    m = p;
  }
  if (b.resolved.schema->name == "MAT_PIECEWISE_LINEAR_PLASTICITY") m = piecewise(b, c, rho, E, nu);
  if (!material_index_.emplace(c.integer("mid"), static_cast<int>(model_.materials.size())).second)
    error(b, c, "mid", "material " + std::to_string(c.integer("mid")) + " is defined twice");
  model_.material_id.push_back(c.integer("mid"));
  model_.materials.push_back(m);
  model_.material_rigid.push_back(b.resolved.schema->name == "MAT_RIGID");
  rigid_fixed_.push_back(b.resolved.schema->name == "MAT_RIGID" ? rigid_constraints(b) : 0);
}

// *MAT_RIGID card 2: CMO = 1 fixes global directions, CON1 the translations and CON2 the
// rotations, each 1 x, 2 y, 3 z, 4 x and y, 5 y and z, 6 z and x, 7 all.
std::uint8_t Builder::rigid_constraints(const KeywordBlock& b) {
  if (b.cards.size() < 2) return 0;
  const CardRecord& c = b.cards[1];
  const double cmo = c.real("cmo");
  if (cmo == 0.0) return 0;
  if (cmo != 1.0) {
    std::ostringstream shown;  // as given: a cast to int is undefined beyond its range
    shown << cmo;
    error(b, c, "cmo", "CMO=" + shown.str() + ": only global constraints (CMO=1) are supported");
    return 0;
  }
  static const std::uint8_t translations[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  // The codes are real fields: checked as reals, cast once known to be in range (-1: not a code).
  auto code = [](double value) { return value >= 0.0 && value < 8.0 ? static_cast<int>(value) : -1; };
  const int con1 = code(c.real("con1")), con2 = code(c.real("con2"));
  if (con1 < 0 || con1 > 7) error(b, c, "con1", "CON1 must be 0..7");
  if (con2 < 0 || con2 > 7) error(b, c, "con2", "CON2 must be 0..7");
  const std::uint8_t fixed_translations = con1 >= 0 && con1 <= 7 ? translations[con1] : 0;
  const std::uint8_t fixed_rotations = con2 >= 0 && con2 <= 7 ? translations[con2] : 0;
  return static_cast<std::uint8_t>(fixed_translations | fixed_rotations << 3);
}

// *MAT_PIECEWISE_LINEAR_PLASTICITY: the yield curve from LCSS (resolved once all curves are
// read), else from the EPS/ES table, else bilinear from SIGY and ETAN.
Material Builder::piecewise(const KeywordBlock& b, const CardRecord& c, double rho, double E, double nu) {
  PiecewiseLinearMaterial m{rho, E, nu, {}, {}};
  // FAIL = 0 (or the 1e21 default) means no failure; a failure strain or a user criterion does not run.
  if (c.real("fail") != 0.0 && c.real("fail") < 1e20) error(b, c, "fail", "failure (FAIL) is not supported yet");
  const CardRecord* rate = b.cards.size() > index_of(b, c) + 1 ? &b.cards[index_of(b, c) + 1] : nullptr;
  if (rate) {
    if (rate->real("c") != 0.0 || rate->real("p") != 0.0) error(b, *rate, "c", "strain-rate effects (C, P) are not supported yet");
    if (rate->integer("lcsr") != 0) error(b, *rate, "lcsr", "strain-rate scaling (LCSR) is not supported yet");
    if (rate->real("vp") != 0.0) error(b, *rate, "vp", "viscoplastic rate formulation (VP) is not supported yet");
  }
  if (rate && rate->integer("lcss") > 0) {
    pending_yield_curves_.push_back({model_.materials.size(), rate->integer("lcss"), &b, rate});
    m.plastic_strain = {0.0};
    m.yield_stress = {1.0};  // replaced once the curve is known
    return m;
  }
  const CardRecord* eps = b.cards.size() > index_of(b, c) + 2 ? &b.cards[index_of(b, c) + 2] : nullptr;
  const CardRecord* es = b.cards.size() > index_of(b, c) + 3 ? &b.cards[index_of(b, c) + 3] : nullptr;
  if (eps && es) {
    for (int k = 1; k <= 8; ++k) {
      const std::string e = numbered("eps", static_cast<std::size_t>(k)), y = numbered("es", static_cast<std::size_t>(k));
      if (!es->has(y)) break;
      m.plastic_strain.push_back(eps->real(e));
      m.yield_stress.push_back(es->real(y));
    }
  }
  if (m.plastic_strain.empty()) {
    const double sigy = c.real("sigy"), etan = c.real("etan");
    if (!(sigy > 0.0)) error(b, c, "sigy", "yield stress must be positive (or give LCSS or the EPS/ES table)");
    if (!(etan >= 0.0 && etan < E)) error(b, c, "etan", "tangent modulus must be in [0, E)");
    m.plastic_strain = {0.0, 1.0};
    m.yield_stress = {sigy, sigy + E * etan / (E - etan)};
  }
  check_yield_curve(b, c, m);
  return m;
}

void Builder::check_yield_curve(const KeywordBlock& b, const CardRecord& c, const PiecewiseLinearMaterial& m) {
  if (m.plastic_strain.front() != 0.0) error(b, c, "lcss", "the yield curve must start at plastic strain 0");
  if (!(m.yield_stress.front() > 0.0)) error(b, c, "lcss", "the initial yield stress must be positive");
  for (std::size_t i = 1; i < m.plastic_strain.size(); ++i)
    if (!(m.plastic_strain[i] > m.plastic_strain[i - 1])) {
      error(b, c, "lcss", "plastic strains of the yield curve must increase");
      break;
    }
}

void Builder::resolve_yield_curves() {
  for (const auto& p : pending_yield_curves_) {
    auto it = curve_index_.find(p.curve);
    if (it == curve_index_.end()) {
      error(*p.block, *p.card, "lcss", "curve " + std::to_string(p.curve) + " does not exist");
      continue;
    }
    auto& m = std::get<PiecewiseLinearMaterial>(model_.materials[p.material]);
    const Curve& curve = model_.curves[static_cast<std::size_t>(it->second)];
    m.plastic_strain = curve.abscissa;
    m.yield_stress = curve.ordinate;
    check_yield_curve(*p.block, *p.card, m);
  }
}

}  // namespace detail
}  // namespace solver
