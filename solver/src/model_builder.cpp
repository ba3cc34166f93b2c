#include "solver/model_builder.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace solver {
namespace {

using keyword::CardRecord;
using keyword::Diagnostics;
using keyword::KeywordBlock;

// Keywords that only ask for output or tune performance: not supported ones are ignored with a
// warning. Anything else the builder does not know would change the physics: an error.
bool ignorable(const std::string& name) {
  static const char* prefixes[] = {"DATABASE_", "CONTROL_ENERGY", "CONTROL_OUTPUT", "CONTROL_CPU", "CONTROL_PARALLEL",
                                   "CONTROL_MPP"};
  return std::any_of(std::begin(prefixes), std::end(prefixes), [&](const char* p) { return name.starts_with(p); });
}

// "n3" for prefix "n" and index 3 (appending, which also keeps GCC 12's -Wrestrict quiet).
std::string numbered(const char* prefix, std::size_t index) { return std::string(prefix).append(std::to_string(index)); }

bool structural(const std::string& name) {
  return name.empty() || name == "KEYWORD" || name == "END" || name == "TITLE" || name == "COMMENT" ||
         name.starts_with("INCLUDE") || name.starts_with("PARAMETER");
}

class Builder {
 public:
  Builder(const keyword::Deck& deck, Diagnostics& diagnostics) : deck_(deck), diagnostics_(diagnostics) {}

  Model run() {
    model_.title = deck_.title();
    nodes();
    for (const KeywordBlock& b : deck_.blocks()) first_pass(b);  // sets, curves, sections, materials
    resolve_yield_curves();
    shells();
    solids();
    for (const KeywordBlock& b : deck_.blocks()) second_pass(b);  // parts, loads, controls, output
    link_parts();
    link_rigid_bodies();
    if (model_.end_time <= 0.0 && model_.end_cycle <= 0)
      diagnostics_.error({deck_.files().empty() ? std::string() : deck_.files()[0].path, 0, 0}, "*CONTROL_TERMINATION", "endtim",
                         "the deck has no termination time (ENDTIM) or cycle count (ENDCYC)");
    return std::move(model_);
  }

 private:
  // --- locations ------------------------------------------------------------------------------
  keyword::SourceLocation at(const KeywordBlock& b, int line = 0) const {
    return {deck_.files()[static_cast<std::size_t>(b.file)].path, line ? line : b.line, 1};
  }
  keyword::SourceLocation at(const KeywordBlock& b, const CardRecord& c) const { return at(b, c.line()); }
  static std::string label(const KeywordBlock& b) { return "*" + b.name; }

  void error(const KeywordBlock& b, const CardRecord& c, const char* field, const std::string& message) {
    diagnostics_.error(at(b, c), label(b), field, message);
  }

  // --- nodes and shells -----------------------------------------------------------------------
  void nodes() {
    const auto& n = deck_.mesh().nodes;
    model_.node_id = n.id;
    model_.position.resize(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      model_.position[i] = Vec3(n.xyz[3 * i], n.xyz[3 * i + 1], n.xyz[3 * i + 2]);
      if (!node_index_.emplace(n.id[i], static_cast<int>(i)).second)
        diagnostics_.error(block_of(keyword::MeshTable::nodes, i), "*NODE", "nid",
                           "node " + std::to_string(n.id[i]) + " is defined twice");
    }
    model_.fixed.assign(n.size(), 0);
    for (std::size_t i = 0; i < n.size(); ++i)  // TC/RC codes on *NODE: 1 x, 2 y, 3 z, 4 xy, 5 yz, 6 zx, 7 all
      model_.fixed[i] = static_cast<std::uint8_t>(constraint_bits(n.tc[i]) | (constraint_bits(n.rc[i]) << 3));
    model_.initial_velocity.assign(n.size(), Vec3::Zero());
    model_.initial_angular_velocity.assign(n.size(), Vec3::Zero());
  }

  static std::uint8_t constraint_bits(int code) {
    static const std::uint8_t bits[8] = {0, 1, 2, 4, 3, 6, 5, 7};
    return code >= 0 && code < 8 ? bits[code] : 0;
  }

  // The location of the block that holds row `row` of a mesh table.
  keyword::SourceLocation block_of(keyword::MeshTable table, std::size_t row) const {
    for (const KeywordBlock& b : deck_.blocks())
      if (b.table == table && row >= b.table_first && row < b.table_first + b.table_count) return at(b);
    return {deck_.files().empty() ? std::string() : deck_.files()[0].path, 0, 0};
  }

  void solids() {
    const auto& s = deck_.mesh().solids;
    model_.solid_id = s.id;
    model_.solid_nodes.resize(s.size());
    model_.solid_part.assign(s.size(), -1);
    for (std::size_t e = 0; e < s.size(); ++e)
      for (std::size_t k = 0; k < 8; ++k) {
        const std::int64_t id = s.nodes[8 * e + k];
        auto it = node_index_.find(id);
        if (it == node_index_.end()) {
          diagnostics_.error(block_of(keyword::MeshTable::solids, e), "*ELEMENT_SOLID", numbered("n", k + 1),
                             "solid " + std::to_string(s.id[e]) + ": node " + std::to_string(id) +
                                 (id == 0 ? " (blank)" : "") + " does not exist");
          model_.solid_nodes[e][k] = 0;
          continue;
        }
        model_.solid_nodes[e][k] = it->second;
      }
  }

  void shells() {
    const auto& s = deck_.mesh().shells;
    model_.shell_id = s.id;
    model_.shell_nodes.resize(s.size());
    model_.shell_part.assign(s.size(), -1);
    model_.shell_thickness.assign(s.size(), 0.0);
    for (std::size_t e = 0; e < s.size(); ++e) {
      bool missing = false;
      for (std::size_t k = 0; k < 4; ++k) {
        const std::int64_t id = s.nodes[4 * e + k];
        auto it = node_index_.find(id);
        if (it == node_index_.end()) {
          missing = true;
          diagnostics_.error(block_of(keyword::MeshTable::shells, e), "*ELEMENT_SHELL", numbered("n", k + 1),
                             "shell " + std::to_string(s.id[e]) + ": node " + std::to_string(id) +
                                 (id == 0 ? " (blank)" : "") + " does not exist");
          model_.shell_nodes[e][k] = 0;
          continue;
        }
        model_.shell_nodes[e][k] = it->second;
      }
      if (!s.thickness.empty()) {
        // One thickness per element: the mean of the corners given (0 means "the section's").
        double t = 0.0;
        int given = 0;
        for (std::size_t k = 0; k < 4; ++k) {
          const double corner = s.thickness[4 * e + k];
          if (corner < 0.0)
            diagnostics_.error(block_of(keyword::MeshTable::shells, e), "*ELEMENT_SHELL_THICKNESS", numbered("thic", k + 1),
                               "shell " + std::to_string(s.id[e]) + ": negative thickness");
          if (corner > 0.0) t += corner, ++given;
        }
        model_.shell_thickness[e] = given ? t / given : 0.0;
      }
      // Degenerate corners: only N3 = N4 (a triangle) is a shell.
      const auto& c = model_.shell_nodes[e];
      if (!missing && (c[0] == c[1] || c[0] == c[2] || c[1] == c[2] || c[0] == c[3] || c[1] == c[3]))
        diagnostics_.error(block_of(keyword::MeshTable::shells, e), "*ELEMENT_SHELL", "n1",
                           "shell " + std::to_string(s.id[e]) + " repeats a node (only N3 = N4, a triangle, may)");
    }
  }

  // --- first pass: what others refer to -------------------------------------------------------
  void first_pass(const KeywordBlock& b) {
    if (!b.resolved.schema) return;
    const std::string& base = b.resolved.schema->name;
    if (base == "SET_NODE_LIST") node_set(b);
    else if (base == "SET_PART_LIST") part_set(b);
    else if (base == "DEFINE_CURVE") curve(b);
    else if (base == "SECTION_SHELL") section(b);
    else if (base == "SECTION_SOLID" || base == "SECTION_SOLID_SPG") solid_section(b);
    else if (base == "MAT_ELASTIC" || base == "MAT_PLASTIC_KINEMATIC" || base == "MAT_PIECEWISE_LINEAR_PLASTICITY" ||
             base == "MAT_RIGID")
      material(b);
    else if (base == "HOURGLASS") hourglass(b);
    else if (base == "CONTROL_SHELL") control_shell(b);
    else if (base == "CONTROL_BULK_VISCOSITY") {
      const CardRecord& c = b.cards.front();
      bulk_quadratic_ = c.real("q1"), bulk_linear_ = c.real("q2");
      if (c.integer("type") != 1 && c.integer("type") != 0)
        diagnostics_.warning(at(b, c), label(b), "type", "TYPE=" + std::to_string(c.integer("type")) + ": runs as the standard form (1) on solids");
    } else if (base == "CONTROL_HOURGLASS") {
      const CardRecord& c = b.cards.front();
      default_hourglass_ = {hourglass_form(b, c, "ihq"), c.real("qh")};
    }
  }

  // *CONTROL_SHELL: INTGRD (card 2) picks Lobatto through the thickness; ISTUPD (card 1) turns
  // the thickness update on. Options that change the element and are not supported stop the run.
  void control_shell(const KeywordBlock& b) {
    for (const CardRecord& c : b.cards) {
      if (c.schema().field_index("intgrd") >= 0) lobatto_ = c.integer("intgrd") == 1;
      if (c.schema().field_index("istupd") >= 0) {
        model_.thickness_update = c.integer("istupd") >= 1;
        if (c.integer("bwc") == 1) error(b, c, "bwc", "the Belytschko-Wong-Chiang warping stiffness (BWC=1) is not supported");
        if (c.integer("proj") != 0) error(b, c, "proj", "warping projection (PROJ) is not supported");
      }
    }
  }

  void node_set(const KeywordBlock& b) {
    const CardRecord* head = main_card(b);
    std::vector<int> nodes;
    for (const CardRecord& c : b.cards) {
      if (&c == head || c.schema().field_index("nid1") < 0) continue;
      for (int k = 1; k <= 8; ++k) {
        const std::string field = numbered("nid", static_cast<std::size_t>(k));
        if (!c.has(field)) continue;
        const std::int64_t id = c.integer(field);
        auto it = node_index_.find(id);
        if (it == node_index_.end()) error(b, c, field.c_str(), "node " + std::to_string(id) + " does not exist");
        else nodes.push_back(it->second);
      }
    }
    if (!node_sets_.emplace(head->integer("sid"), std::move(nodes)).second)
      error(b, *head, "sid", "node set " + std::to_string(head->integer("sid")) + " is defined twice");
  }

  void part_set(const KeywordBlock& b) {
    const CardRecord* head = main_card(b);
    std::vector<std::int64_t> parts;
    for (const CardRecord& c : b.cards)
      if (&c != head && c.schema().field_index("pid1") >= 0)
        for (int k = 1; k <= 8; ++k)
          if (c.has(numbered("pid", static_cast<std::size_t>(k)))) parts.push_back(c.integer(numbered("pid", static_cast<std::size_t>(k))));
    if (!part_sets_.emplace(head->integer("sid"), std::move(parts)).second)
      error(b, *head, "sid", "part set " + std::to_string(head->integer("sid")) + " is defined twice");
  }

  void curve(const KeywordBlock& b) {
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

  void section(const KeywordBlock& b) {
    const CardRecord& c = *main_card(b);
    const CardRecord* thick = b.cards.size() > index_of(b, c) + 1 ? &b.cards[index_of(b, c) + 1] : nullptr;
    const std::int64_t elform = c.integer("elform");
    if (elform != 2) error(b, c, "elform", "ELFORM=" + std::to_string(elform) + " is not supported: the solver has the Belytschko-Lin-Tsay shell (ELFORM=2)");
    if (c.integer("qr") != 0) error(b, c, "qr", "only Gauss (QR=0) or Lobatto (*CONTROL_SHELL INTGRD=1) through-thickness rules are supported");
    if (c.integer("icomp") != 0) error(b, c, "icomp", "layered composites (ICOMP=1) are not supported");
    ShellSection s;
    s.shear_factor = c.real("shrf") > 0.0 ? c.real("shrf") : 1.0;
    const std::int64_t nip = c.integer("nip") == 0 ? 2 : c.integer("nip");
    section_nip_.push_back(static_cast<int>(nip));
    s.thickness = thick ? thick->real("t1") : 0.0;
    if (thick && (thick->real("t2") != s.thickness || thick->real("t3") != s.thickness || thick->real("t4") != s.thickness) &&
        (thick->has("t2") || thick->has("t3") || thick->has("t4")))
      diagnostics_.warning(at(b, *thick), label(b), "t2", "corner thicknesses differ: the element uses T1 everywhere");
    if (!(s.thickness > 0.0) && thick) error(b, *thick, "t1", "shell thickness must be positive");
    if (thick && thick->real("nloc") != 0.0) error(b, *thick, "nloc", "reference-surface offsets (NLOC) are not supported");
    if (thick && thick->real("marea") != 0.0) error(b, *thick, "marea", "non-structural mass (MAREA) is not supported");
    model_.section_id.push_back(c.integer("secid"));
    if (solid_section_index_.count(c.integer("secid")) ||
        !section_index_.emplace(c.integer("secid"), static_cast<int>(model_.sections.size())).second)
      error(b, c, "secid", "section " + std::to_string(c.integer("secid")) + " is defined twice");
    section_blocks_.push_back(&b);
    model_.sections.push_back(std::move(s));
  }

  void solid_section(const KeywordBlock& b) {
    const CardRecord& c = *main_card(b);
    const std::int64_t elform = c.integer("elform");
    const bool spg = b.resolved.schema->name == "SECTION_SOLID_SPG";
    if (spg && elform != 47) error(b, c, "elform", "*SECTION_SOLID_SPG needs ELFORM=47 (SPG particles)");
    else if (!spg && elform == 47) error(b, c, "elform", "ELFORM=47 needs the SPG cards of *SECTION_SOLID_SPG");
    else if (!spg && elform != 1)
      error(b, c, "elform", "ELFORM=" + std::to_string(elform) + " is not supported: the solver has the one-point hexahedron (ELFORM=1) and SPG particles (ELFORM=47)");
    model_.solid_section_id.push_back(c.integer("secid"));
    if (section_index_.count(c.integer("secid")) ||
        !solid_section_index_.emplace(c.integer("secid"), static_cast<int>(model_.solid_sections.size())).second)
      error(b, c, "secid", "section " + std::to_string(c.integer("secid")) + " is defined twice");
    model_.solid_sections.emplace_back();
    solid_section_spg_.push_back(spg && b.cards.size() >= index_of(b, c) + 3 ? spg_section(b, b.cards[index_of(b, c) + 1], b.cards[index_of(b, c) + 2]) : -1);
    if (spg && solid_section_spg_.back() < 0) error(b, c, "elform", "*SECTION_SOLID_SPG needs its two SPG cards");
  }

  // The two SPG cards; what the solver does not do stops the run, what does not change the
  // mechanics is warned about.
  int spg_section(const KeywordBlock& b, const CardRecord& kernel, const CardRecord& failure) {
    SpgSection s;
    const char* names[3] = {"dx", "dy", "dz"};
    for (int k = 0; k < 3; ++k) {
      const double d = kernel.real(names[k]);
      s.dilation[k] = d == 0.0 ? 1.5 : d;
      if (s.dilation[k] < 1.0) error(b, kernel, names[k], "a dilation below 1.0 leaves particles without neighbours (LS-DYNA asks for 1.4-1.8)");
    }
    const std::int64_t spline = kernel.integer("ispline");
    if (spline == 2) s.shape = KernelShape::spherical;
    else if (spline != 0) error(b, kernel, "ispline", "ISPLINE=" + std::to_string(spline) + " is not supported: the cubic spline with a box (0) or ball (2) support is");
    const std::int64_t type = kernel.integer("kernel");
    if (type < 0 || type > 2) error(b, kernel, "kernel", "KERNEL must be 0 (updated Lagrangian), 1 (Eulerian) or 2 (pseudo-Lagrangian)");
    s.eulerian = type == 1;
    const std::int64_t smstep = kernel.integer("smstep");
    s.update_interval = smstep > 0 ? static_cast<int>(smstep) : (type == 1 ? 5 : type == 2 ? 30 : 15);
    if (kernel.real("msc") != 0.0) diagnostics_.warning(at(b, kernel), label(b), "msc", "MSC is not used: the regular smoothing runs");
    const std::int64_t idam = failure.integer("idam");
    if (idam != 0 && idam != 1)
      error(b, failure, "idam", "IDAM=" + std::to_string(idam) + " is not supported: bonds fail on the effective plastic strain (IDAM=1)");
    s.failure_strain = failure.real("fs");
    if (!(s.failure_strain > 0.0)) error(b, failure, "fs", "FS must be positive");
    s.stretch = failure.has("stretch") && failure.real("stretch") > 0.0 ? failure.real("stretch") : 1e10;
    if (!(s.stretch > 1.0)) error(b, failure, "stretch", "STRETCH must be above 1 (a ratio of lengths)");
    const std::int64_t itb = failure.integer("itb");
    if (itb == 1 || itb == 2) error(b, failure, "itb", "ITB=" + std::to_string(itb) + " is not supported: the solver has momentum-consistent SPG (ITB=3)");
    else if (itb != 3) diagnostics_.warning(at(b, failure), label(b), "itb", "ITB=" + std::to_string(itb) + ": runs as momentum-consistent SPG (ITB=3)");
    if (failure.integer("boxid") != 0) error(b, failure, "boxid", "an active SPG box (BOXID) is not supported: the whole part is SPG");
    if (failure.real("isc") != 0.0) diagnostics_.warning(at(b, failure), label(b), "isc", "self-contact of failed particles (ISC) is not applied");
    if (failure.real("msfac") != 0.0 && failure.real("msfac") != 1.0)
      diagnostics_.warning(at(b, failure), label(b), "msfac", "MSFAC is not applied: surface particles keep their full quadrature weight");
    if (failure.real("pdamp") != -0.001 && failure.real("pdamp") != 0.0)
      diagnostics_.warning(at(b, failure), label(b), "pdamp", "PDAMP is not applied (the smoothing alone stabilises)");
    // One kernel type per model: the particles share one kernel update (spg_particles.hpp).
    if (!model_.spg_sections.empty() && model_.spg_sections.front().eulerian != s.eulerian)
      error(b, kernel, "kernel", "every *SECTION_SOLID_SPG of a model must have the same kind of KERNEL (Eulerian 1, or Lagrangian 0/2)");
    model_.spg_sections.push_back(s);
    return static_cast<int>(model_.spg_sections.size()) - 1;
  }

  void material(const KeywordBlock& b) {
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
  std::uint8_t rigid_constraints(const KeywordBlock& b) {
    if (b.cards.size() < 2) return 0;
    const CardRecord& c = b.cards[1];
    const double cmo = c.real("cmo");
    if (cmo == 0.0) return 0;
    if (cmo != 1.0) {
      error(b, c, "cmo", "CMO=" + std::to_string(static_cast<int>(cmo)) + ": only global constraints (CMO=1) are supported");
      return 0;
    }
    static const std::uint8_t translations[8] = {0, 1, 2, 4, 3, 6, 5, 7};
    const auto con1 = static_cast<int>(c.real("con1")), con2 = static_cast<int>(c.real("con2"));
    if (con1 < 0 || con1 > 7) error(b, c, "con1", "CON1 must be 0..7");
    if (con2 < 0 || con2 > 7) error(b, c, "con2", "CON2 must be 0..7");
    const std::uint8_t fixed_translations = con1 >= 0 && con1 <= 7 ? translations[con1] : 0;
    const std::uint8_t fixed_rotations = con2 >= 0 && con2 <= 7 ? translations[con2] : 0;
    return static_cast<std::uint8_t>(fixed_translations | fixed_rotations << 3);
  }

  // *MAT_PIECEWISE_LINEAR_PLASTICITY: the yield curve from LCSS (resolved once all curves are
  // read), else from the EPS/ES table, else bilinear from SIGY and ETAN.
  Material piecewise(const KeywordBlock& b, const CardRecord& c, double rho, double E, double nu) {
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

  void check_yield_curve(const KeywordBlock& b, const CardRecord& c, const PiecewiseLinearMaterial& m) {
    if (m.plastic_strain.front() != 0.0) error(b, c, "lcss", "the yield curve must start at plastic strain 0");
    if (!(m.yield_stress.front() > 0.0)) error(b, c, "lcss", "the initial yield stress must be positive");
    for (std::size_t i = 1; i < m.plastic_strain.size(); ++i)
      if (!(m.plastic_strain[i] > m.plastic_strain[i - 1])) {
        error(b, c, "lcss", "plastic strains of the yield curve must increase");
        break;
      }
  }

  void resolve_yield_curves() {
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

  // *HOURGLASS IHQ = 0 takes the type of *CONTROL_HOURGLASS, read after all blocks are seen.
  void hourglass(const KeywordBlock& b) {
    const CardRecord& c = *main_card(b);
    const bool inherits = c.integer("ihq") == 0;
    const PartHourglass entry{{hourglass_form(b, c, "ihq"), c.real("qm")}, inherits};
    if (!hourglass_.emplace(c.integer("hgid"), entry).second)
      error(b, c, "hgid", "hourglass " + std::to_string(c.integer("hgid")) + " is defined twice");
  }

  // Shells know LS-DYNA's two Belytschko-Tsay forms: IHQ 1-3 viscous, IHQ 4-5 stiffness. Other
  // types (solid-element forms, type 8 for fully integrated shells) are named and run as the
  // stiffness form, so that nobody believes they are running them.
  // IHQ = 0 reads as LS-DYNA's default type 1 (a *HOURGLASS then inherits the control's type).
  HourglassForm hourglass_form(const KeywordBlock& b, const CardRecord& c, const char* field) {
    const std::int64_t ihq = c.integer(field);
    if (ihq >= 0 && ihq <= 3) return HourglassForm::viscous;
    if (ihq != 4 && ihq != 5)
      diagnostics_.warning(at(b, c), label(b), field,
                           "IHQ=" + std::to_string(ihq) + ": not a shell hourglass type; runs as the stiffness form (IHQ 4)");
    return HourglassForm::stiffness;
  }

  // --- second pass ----------------------------------------------------------------------------
  void second_pass(const KeywordBlock& b) {
    if (structural(b.name) || b.table != keyword::MeshTable::none) return;
    const std::string base = b.resolved.schema ? b.resolved.schema->name : std::string();
    if (base == "PART") parts(b);
    else if (base == "BOUNDARY_SPC_NODE" || base == "BOUNDARY_SPC_SET") spc(b);
    else if (base == "BOUNDARY_PRESCRIBED_MOTION_NODE" || base == "BOUNDARY_PRESCRIBED_MOTION_SET" ||
             base == "BOUNDARY_PRESCRIBED_MOTION_RIGID")
      prescribed(b);
    else if (base == "INITIAL_VELOCITY") initial_velocity(b);
    else if (base == "INITIAL_VELOCITY_NODE") initial_velocity_node(b);
    else if (base == "CONTROL_TERMINATION") termination(b);
    else if (base == "CONTROL_TIMESTEP") timestep(b);
    else if (base == "CONTACT_AUTOMATIC_SINGLE_SURFACE") contact(b);
    else if (base == "DATABASE_GLSTAT") model_.output.glstat = b.cards.front().real("dt");
    else if (base == "DATABASE_NODOUT") model_.output.nodout = b.cards.front().real("dt");
    else if (base == "DATABASE_BNDOUT") model_.output.bndout = b.cards.front().real("dt");
    else if (base == "DATABASE_BINARY_D3PLOT") model_.output.d3plot = b.cards.front().real("dt");
    else if (base == "DATABASE_HISTORY_NODE" || base == "DATABASE_HISTORY_NODE_SET") history(b, base.ends_with("_SET"));
    else if (base == "CONSTRAINED_EXTRA_NODES_SET" || base == "CONSTRAINED_EXTRA_NODES_NODE" ||
             base == "CONSTRAINED_NODAL_RIGID_BODY")
      pending_rigid_.push_back(&b);  // once the parts are known
    else if (base == "SET_NODE_LIST" || base == "SET_PART_LIST" || base == "DEFINE_CURVE" || base == "SECTION_SHELL" ||
             base == "SECTION_SOLID" || base == "SECTION_SOLID_SPG" ||
             base == "MAT_ELASTIC" || base == "MAT_PLASTIC_KINEMATIC" || base == "MAT_PIECEWISE_LINEAR_PLASTICITY" ||
             base == "MAT_RIGID" ||
             base == "HOURGLASS" || base == "CONTROL_BULK_VISCOSITY" ||
             base == "CONTROL_SHELL" || base == "CONTROL_HOURGLASS" || base == "ELEMENT_SHELL_THICKNESS") {
      // read in the first pass
    } else if (ignorable(b.name)) {
      diagnostics_.warning(at(b), label(b), "", "not supported by the solver: ignored (output or tuning only)");
    } else {
      diagnostics_.error(at(b), label(b), "", "not supported by the solver: it would change the model, so the run stops here");
    }
  }

  void parts(const KeywordBlock& b) {
    for (std::size_t i = 0; i + 1 < b.cards.size(); i += 2) {
      const CardRecord& data = b.cards[i + 1];
      Part p;
      p.id = data.integer("pid");
      p.heading = b.cards[i].text("heading");
      pending_parts_.push_back({p, &b, &data});
    }
  }

  void link_parts() {
    std::unordered_map<std::int64_t, int> part_index;
    for (auto& [part, block, card] : pending_parts_) {
      auto section = section_index_.find(card->integer("secid"));
      auto solid_section = solid_section_index_.find(card->integer("secid"));
      auto material = material_index_.find(card->integer("mid"));
      if (section != section_index_.end()) part.section = section->second;
      else if (solid_section != solid_section_index_.end()) {
        part.solid_section = solid_section->second;
        part.spg_section = solid_section_spg_[static_cast<std::size_t>(solid_section->second)];
      }
      else
        error(*block, *card, "secid",
              "section " + std::to_string(card->integer("secid")) + " does not exist (or is not a *SECTION_SHELL or *SECTION_SOLID)");
      if (material == material_index_.end())
        error(*block, *card, "mid", "material " + std::to_string(card->integer("mid")) + " does not exist (or is not supported)");
      else part.material = material->second;
      if (part.spg_section >= 0 && part.material >= 0 && model_.material_rigid[static_cast<std::size_t>(part.material)])
        error(*block, *card, "mid", "an SPG part (ELFORM 47) cannot be *MAT_RIGID: attach its particles to a rigid part instead");
      if (card->integer("hgid") != 0 && !hourglass_.count(card->integer("hgid")))
        error(*block, *card, "hgid", "hourglass " + std::to_string(card->integer("hgid")) + " does not exist");
      if (!part_index.emplace(part.id, static_cast<int>(model_.parts.size())).second)
        error(*block, *card, "pid", "part " + std::to_string(part.id) + " is defined twice");
      model_.parts.push_back(part);
      part_hourglass_.push_back(card->integer("hgid"));
    }
    // Sections get their integration rule and hourglass coefficient (one section per part use).
    for (std::size_t s = 0; s < model_.sections.size(); ++s) {
      const auto rule = lobatto_ ? ThicknessRule::lobatto : ThicknessRule::gauss;
      model_.sections[s].points = thickness_points(section_nip_[s], rule);
      if (model_.sections[s].points.zeta.empty())
        diagnostics_.error(at(*section_blocks_[s]), label(*section_blocks_[s]), "nip",
                           "NIP=" + std::to_string(section_nip_[s]) + " is not available for the " +
                               (lobatto_ ? "Lobatto (3..5)" : "Gauss (1..10)") + " rule");
      model_.sections[s].hourglass = default_hourglass_;  // QM = 0.1, viscous, unless *CONTROL_HOURGLASS says
      model_.sections[s].update_thickness = model_.thickness_update;
    }
    for (SolidSection& s : model_.solid_sections)
      s.hourglass = default_hourglass_, s.bulk_quadratic = bulk_quadratic_, s.bulk_linear = bulk_linear_;
    link_contacts(part_index);
    // A part with its own *HOURGLASS gets its own copy of the section, so that parts sharing a
    // section keep their own coefficients.
    for (std::size_t p = 0; p < model_.parts.size(); ++p)
      if (part_hourglass_[p] != 0 && model_.parts[p].section >= 0) {
        ShellSection copy = model_.sections[static_cast<std::size_t>(model_.parts[p].section)];
        const PartHourglass& own = hourglass_[part_hourglass_[p]];
        copy.hourglass = own.hourglass;
        if (own.inherits_form) copy.hourglass.form = default_hourglass_.form;
        model_.section_id.push_back(model_.section_id[static_cast<std::size_t>(model_.parts[p].section)]);
        model_.parts[p].section = static_cast<int>(model_.sections.size());
        model_.sections.push_back(std::move(copy));
      } else if (part_hourglass_[p] != 0 && model_.parts[p].solid_section >= 0) {
        const PartHourglass& own = hourglass_[part_hourglass_[p]];
        SolidSection copy = model_.solid_sections[static_cast<std::size_t>(model_.parts[p].solid_section)];
        copy.hourglass = own.hourglass;
        if (own.inherits_form) copy.hourglass.form = default_hourglass_.form;
        model_.solid_section_id.push_back(model_.solid_section_id[static_cast<std::size_t>(model_.parts[p].solid_section)]);
        model_.parts[p].solid_section = static_cast<int>(model_.solid_sections.size());
        model_.solid_sections.push_back(copy);
      }
    link_elements(part_index, keyword::MeshTable::shells, model_.shell_part);
    link_elements(part_index, keyword::MeshTable::solids, model_.solid_part);
    for (std::size_t e = 0; e < model_.n_shells(); ++e) {
      const int p = model_.shell_part[e];
      if (p >= 0 && model_.shell_thickness[e] == 0.0 && model_.parts[static_cast<std::size_t>(p)].section >= 0)
        model_.shell_thickness[e] = model_.sections[static_cast<std::size_t>(model_.parts[static_cast<std::size_t>(p)].section)].thickness;
    }
  }

  // Rigid bodies: one per *MAT_RIGID part (its elements' nodes), plus extra nodes, plus nodal
  // rigid bodies. A node may belong to one body only.
  void link_rigid_bodies() {
    std::unordered_map<std::int64_t, int> body_of_part;
    std::vector<std::vector<int>> nodes;
    for (std::size_t p = 0; p < model_.parts.size(); ++p) {
      const int m = model_.parts[p].material;
      if (m < 0 || !model_.material_rigid[static_cast<std::size_t>(m)]) continue;
      body_of_part[model_.parts[p].id] = static_cast<int>(model_.rigid_bodies.size());
      model_.rigid_bodies.push_back({model_.parts[p].id, {}, rigid_fixed_[static_cast<std::size_t>(m)]});
      nodes.emplace_back();
      for (std::size_t e = 0; e < model_.n_shells(); ++e)
        if (model_.shell_part[e] == static_cast<int>(p)) nodes.back().insert(nodes.back().end(), model_.shell_nodes[e].begin(), model_.shell_nodes[e].end());
      for (std::size_t e = 0; e < model_.n_solids(); ++e)
        if (model_.solid_part[e] == static_cast<int>(p)) nodes.back().insert(nodes.back().end(), model_.solid_nodes[e].begin(), model_.solid_nodes[e].end());
    }
    for (const KeywordBlock* b : pending_rigid_) {
      const std::string& base = b->resolved.schema->name;
      for (const CardRecord& c : b->cards) {
        if (c.schema().field_index("pid") < 0) continue;  // a title card
        std::vector<int> add;
        if (base == "CONSTRAINED_EXTRA_NODES_NODE") {
          const int n = node_of(*b, c, "nid");
          if (n >= 0) add.push_back(n);
        } else if (const std::vector<int>* set = nodes_of_set(*b, c, "nsid")) {
          add = *set;
        }
        if (base == "CONSTRAINED_NODAL_RIGID_BODY") {
          if (c.integer("cid") != 0) error(*b, c, "cid", "a local system for the nodal rigid body is not supported");
          model_.rigid_bodies.push_back({c.integer("pid"), {}, 0});
          nodes.push_back(add);
          continue;
        }
        auto it = body_of_part.find(c.integer("pid"));
        if (it == body_of_part.end()) {
          error(*b, c, "pid", "part " + std::to_string(c.integer("pid")) + " is not a *MAT_RIGID part");
          continue;
        }
        auto& list = nodes[static_cast<std::size_t>(it->second)];
        list.insert(list.end(), add.begin(), add.end());
      }
    }
    for (const PendingRigidMotion& m : pending_rigid_motions_) {
      auto it = body_of_part.find(m.card->integer("pid"));
      if (it == body_of_part.end())
        error(*m.block, *m.card, "pid", "part " + std::to_string(m.card->integer("pid")) + " is not a *MAT_RIGID part");
      else model_.prescribed[m.motion].rigid_body = it->second;
    }
    std::vector<int> owner(model_.n_nodes(), -1);
    for (std::size_t r = 0; r < nodes.size(); ++r) {
      auto& list = nodes[r];
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
      for (int n : list) {
        if (owner[static_cast<std::size_t>(n)] >= 0)
          diagnostics_.error({deck_.files().empty() ? std::string() : deck_.files()[0].path, 0, 0}, "*MAT_RIGID", "",
                             "node " + std::to_string(model_.node_id[static_cast<std::size_t>(n)]) + " belongs to two rigid bodies (" +
                                 std::to_string(model_.rigid_bodies[static_cast<std::size_t>(owner[static_cast<std::size_t>(n)])].id) +
                                 " and " + std::to_string(model_.rigid_bodies[r].id) + ")");
        owner[static_cast<std::size_t>(n)] = static_cast<int>(r);
      }
      model_.rigid_bodies[r].nodes = std::move(list);
    }
    // A node that moves with a body cannot also carry its own constraint: it would be overruled.
    std::vector<std::uint8_t> constrained = model_.fixed;
    for (const PrescribedMotion& p : model_.prescribed)
      for (int n : p.nodes) constrained[static_cast<std::size_t>(n)] = 1;
    for (std::size_t n = 0; n < owner.size(); ++n) {
      if (owner[n] < 0 || constrained[n] == 0) continue;
      const RigidBodyDefinition& body = model_.rigid_bodies[static_cast<std::size_t>(owner[n])];
      diagnostics_.error({deck_.files().empty() ? std::string() : deck_.files()[0].path, 0, 0}, "*MAT_RIGID", "",
                         "node " + std::to_string(model_.node_id[n]) + " of rigid body " + std::to_string(body.id) +
                             " has an SPC or a prescribed motion: constrain the body (*MAT_RIGID CMO, CON1, CON2) instead");
    }
  }

  // Each element's part, which must exist and have a section of the element's kind.
  void link_elements(const std::unordered_map<std::int64_t, int>& part_index, keyword::MeshTable table, std::vector<int>& element_part) {
    const bool shell = table == keyword::MeshTable::shells;
    const auto& elements = shell ? deck_.mesh().shells : deck_.mesh().solids;
    const std::string keyword = shell ? "*ELEMENT_SHELL" : "*ELEMENT_SOLID", kind = shell ? "shell " : "solid ";
    for (std::size_t e = 0; e < elements.size(); ++e) {
      auto it = part_index.find(elements.part[e]);
      if (it == part_index.end()) {
        diagnostics_.error(block_of(table, e), keyword, "pid",
                           kind + std::to_string(elements.id[e]) + ": part " + std::to_string(elements.part[e]) + " does not exist");
        continue;
      }
      element_part[e] = it->second;
      const Part& part = model_.parts[static_cast<std::size_t>(it->second)];
      if ((shell ? part.solid_section : part.section) >= 0)
        diagnostics_.error(block_of(table, e), keyword, "pid",
                           kind + std::to_string(elements.id[e]) + ": part " + std::to_string(part.id) + " has a " +
                               (shell ? "*SECTION_SOLID" : "*SECTION_SHELL"));
    }
  }

  const std::vector<int>* nodes_of_set(const KeywordBlock& b, const CardRecord& c, const char* field) {
    auto it = node_sets_.find(c.integer(field));
    if (it == node_sets_.end()) {
      error(b, c, field, "node set " + std::to_string(c.integer(field)) + " does not exist");
      return nullptr;
    }
    return &it->second;
  }

  int node_of(const KeywordBlock& b, const CardRecord& c, const char* field) {
    auto it = node_index_.find(c.integer(field));
    if (it == node_index_.end()) {
      error(b, c, field, "node " + std::to_string(c.integer(field)) + " does not exist");
      return -1;
    }
    return it->second;
  }

  void spc(const KeywordBlock& b) {
    const bool set = b.resolved.schema->name.ends_with("_SET");
    for (const CardRecord& c : b.cards) {
      if (c.schema().field_index("dofx") < 0) continue;
      if (c.integer("cid") != 0) error(b, c, "cid", "constraints in a local coordinate system (CID) are not supported");
      std::uint8_t bits = 0;
      const char* dofs[6] = {"dofx", "dofy", "dofz", "dofrx", "dofry", "dofrz"};
      for (int k = 0; k < 6; ++k)
        if (c.integer(dofs[k]) != 0) bits = static_cast<std::uint8_t>(bits | (1u << k));
      std::vector<int> nodes;
      if (set) {
        if (const auto* n = nodes_of_set(b, c, "nsid")) nodes = *n;
      } else if (const int n = node_of(b, c, "nid"); n >= 0) {
        nodes.push_back(n);
      }
      for (int n : nodes) model_.fixed[static_cast<std::size_t>(n)] |= bits;
    }
  }

  void prescribed(const KeywordBlock& b) {
    const bool set = b.resolved.schema->name.ends_with("_SET");
    for (const CardRecord& c : b.cards) {
      if (c.schema().field_index("dof") < 0) continue;
      PrescribedMotion p;
      const std::int64_t dof = c.integer("dof"), vad = c.integer("vad");
      if (dof >= 1 && dof <= 3) p.component = static_cast<int>(dof - 1);
      else if (dof >= 5 && dof <= 7) p.component = static_cast<int>(dof - 2);
      else error(b, c, "dof", "DOF=" + std::to_string(dof) + " is not supported (1-3 translations, 5-7 rotations)");
      if (vad == 0) p.quantity = PrescribedMotion::Quantity::velocity;
      else if (vad == 1) p.quantity = PrescribedMotion::Quantity::acceleration;
      else if (vad == 2) p.quantity = PrescribedMotion::Quantity::displacement;
      else error(b, c, "vad", "VAD=" + std::to_string(vad) + " is not supported (0 velocity, 1 acceleration, 2 displacement)");
      if (c.integer("vid") != 0) error(b, c, "vid", "motion along a vector (VID) is not supported");
      auto curve = curve_index_.find(c.integer("lcid"));
      if (curve == curve_index_.end()) error(b, c, "lcid", "curve " + std::to_string(c.integer("lcid")) + " does not exist");
      else p.curve = curve->second;
      p.scale = c.real("sf");
      p.birth = c.real("birth");
      p.death = c.real("death") == 0.0 ? 1e28 : c.real("death");
      p.from_set = set;
      if (b.resolved.schema->name.ends_with("_RIGID")) {
        p.set_id = c.integer("pid");  // the body is found once the rigid parts are known
        pending_rigid_motions_.push_back({model_.prescribed.size(), &b, &c});
      } else if (set) {
        p.set_id = c.integer("nsid");
        if (const auto* n = nodes_of_set(b, c, "nsid")) p.nodes = *n;
      } else {
        p.set_id = c.integer("nid");
        if (const int n = node_of(b, c, "nid"); n >= 0) p.nodes.push_back(n);
      }
      model_.prescribed.push_back(std::move(p));
    }
  }

  void initial_velocity(const KeywordBlock& b) {
    const CardRecord& head = b.cards.at(0);
    const CardRecord& values = b.cards.at(1);
    if (head.integer("nsidex") != 0 || head.integer("boxid") != 0 || head.integer("icid") != 0)
      error(b, head, "nsidex", "exempted sets, boxes and local systems are not supported");
    const Vec3 v(values.real("vx"), values.real("vy"), values.real("vz"));
    const Vec3 w(values.real("vxr"), values.real("vyr"), values.real("vzr"));
    const std::int64_t nsid = head.integer("nsid");
    if (nsid == 0) {  // every node
      for (std::size_t n = 0; n < model_.n_nodes(); ++n) model_.initial_velocity[n] = v, model_.initial_angular_velocity[n] = w;
    } else if (const auto* nodes = nodes_of_set(b, head, "nsid")) {
      for (int n : *nodes) model_.initial_velocity[static_cast<std::size_t>(n)] = v, model_.initial_angular_velocity[static_cast<std::size_t>(n)] = w;
    }
  }

  void initial_velocity_node(const KeywordBlock& b) {
    for (const CardRecord& c : b.cards) {
      if (c.integer("icid") != 0) error(b, c, "icid", "local coordinate systems are not supported");
      if (const int n = node_of(b, c, "nid"); n >= 0) {
        model_.initial_velocity[static_cast<std::size_t>(n)] = Vec3(c.real("vx"), c.real("vy"), c.real("vz"));
        model_.initial_angular_velocity[static_cast<std::size_t>(n)] = Vec3(c.real("vxr"), c.real("vyr"), c.real("vzr"));
      }
    }
  }

  // Contacts are built after the parts (their part sets name parts by id): kept until then.
  void contact(const KeywordBlock& b) { pending_contacts_.push_back(&b); }

  void link_contacts(const std::unordered_map<std::int64_t, int>& part_index) {
    for (const KeywordBlock* block : pending_contacts_) {
      const KeywordBlock& b = *block;
      const CardRecord* c1 = main_card(b);
      const std::size_t first = index_of(b, *c1);
      auto card = [&](std::size_t k) { return first + k < b.cards.size() ? &b.cards[first + k] : nullptr; };
      ContactDefinition d;
      const std::int64_t ssid = c1->integer("ssid"), sstyp = c1->integer("sstyp");
      auto add_part = [&](std::int64_t id, const char* field) {
        auto it = part_index.find(id);
        if (it == part_index.end()) error(b, *c1, field, "part " + std::to_string(id) + " does not exist");
        else d.parts.push_back(it->second);
      };
      if (ssid == 0 || sstyp == 5) {
        for (std::size_t p = 0; p < model_.parts.size(); ++p) d.parts.push_back(static_cast<int>(p));
      } else if (sstyp == 2) {
        auto it = part_sets_.find(ssid);
        if (it == part_sets_.end()) error(b, *c1, "ssid", "part set " + std::to_string(ssid) + " does not exist");
        else for (std::int64_t id : it->second) add_part(id, "ssid");
      } else if (sstyp == 3) {
        add_part(ssid, "ssid");
      } else {
        error(b, *c1, "sstyp", "SSTYP=" + std::to_string(sstyp) + " is not supported (2 part set, 3 part, 5 all, or SSID=0)");
      }
      if (const CardRecord* c2 = card(1)) {
        d.static_friction = c2->real("fs");
        d.dynamic_friction = c2->real("fd");
        d.decay = c2->real("dc");
        d.birth = c2->real("bt");
        d.death = c2->real("dt") == 0.0 ? 1e20 : c2->real("dt");
        if (c2->real("vc") != 0.0 || c2->real("vdc") != 0.0)
          error(b, *c2, c2->real("vc") != 0.0 ? "vc" : "vdc", "viscous friction (VC) and contact damping (VDC) are not supported yet");
      }
      double sofscl = 0.1;
      if (const CardRecord* c3 = card(2)) {
        d.penalty_scale = c3->real("sfs") > 0.0 ? c3->real("sfs") : 1.0;
        d.thickness_scale = c3->real("sfst") > 0.0 ? c3->real("sfst") : 1.0;
        d.thickness = c3->real("sst");
      }
      if (const CardRecord* a = card(3)) {
        if (a->integer("soft") == 2) error(b, *a, "soft", "SOFT=2 (segment-based contact) is not supported");
        if (a->has("sofscl")) sofscl = a->real("sofscl");
      }
      for (std::size_t k = 4; card(k); ++k)
        for (std::size_t f = 0; f < card(k)->values().size(); ++f)
          if (!std::holds_alternative<std::monostate>(card(k)->values()[f])) {
            diagnostics_.warning(at(b, *card(k)), label(b), card(k)->schema().fields[f].name,
                                 "optional contact cards B and beyond are not supported: their values are ignored");
            f = card(k)->values().size();
          }
      // The soft-constraint stiffness 0.1 m / dt^2 is LS-DYNA's SOFT = 1 with SOFSCL = 0.1.
      d.penalty_scale *= sofscl / 0.1;
      model_.contacts.push_back(std::move(d));
    }
  }

  void termination(const KeywordBlock& b) {
    const CardRecord& c = b.cards.front();
    model_.end_time = c.real("endtim");
    model_.end_cycle = c.integer("endcyc");
    if (c.real("dtmin") != 0.0 || c.real("endeng") != 0.0)
      diagnostics_.warning(at(b, c), label(b), "dtmin", "DTMIN and ENDENG are not supported: ignored");
  }

  void timestep(const KeywordBlock& b) {
    const CardRecord& c = b.cards.front();
    const double tssfac = c.real("tssfac");
    model_.time_step_scale = tssfac > 0.0 ? tssfac : 0.9;
    model_.mass_scaling_step = c.real("dt2ms");
    if (c.integer("isdo") != 0) error(b, c, "isdo", "only ISDO=0 (shell length from area and longest side) is supported");
    if (c.integer("lctm") != 0) error(b, c, "lctm", "a time-step limit curve (LCTM) is not supported");
    if (c.integer("ms1st") != 0) error(b, c, "ms1st", "mass scaling on the first step only (MS1ST) is not supported");
    for (const CardRecord& card : b.cards) {
      if (card.schema().field_index("dt2msf") < 0) continue;
      for (const char* field : {"dt2msf", "dt2mslc", "imscl"})
        if (card.has(field) && card.real(field) != 0.0)
          error(b, card, field, std::string(field) + " (mass scaling options) is not supported");
    }
  }

  void history(const KeywordBlock& b, bool sets) {
    for (const CardRecord& c : b.cards)
      for (int k = 1; k <= 8; ++k) {
        const std::string field = numbered("id", static_cast<std::size_t>(k));
        if (!c.has(field)) continue;
        if (sets) {
          if (const auto* nodes = nodes_of_set(b, c, field.c_str()))
            model_.output.history_nodes.insert(model_.output.history_nodes.end(), nodes->begin(), nodes->end());
        } else if (const int n = node_of(b, c, field.c_str()); n >= 0) {
          model_.output.history_nodes.push_back(n);
        }
      }
  }

  // The first card after the option cards (_TITLE, _ID).
  static const CardRecord* main_card(const KeywordBlock& b) {
    std::size_t skip = 0;
    for (const auto* option : b.resolved.options) skip += option->cards.size();
    return skip < b.cards.size() ? &b.cards[skip] : &b.cards.front();
  }
  static std::size_t index_of(const KeywordBlock& b, const CardRecord& c) { return static_cast<std::size_t>(&c - b.cards.data()); }

  struct PendingYieldCurve {
    std::size_t material;
    std::int64_t curve;
    const KeywordBlock* block;
    const CardRecord* card;
  };

  struct PendingPart {
    Part part;
    const KeywordBlock* block;
    const CardRecord* card;
  };

  const keyword::Deck& deck_;
  Diagnostics& diagnostics_;
  Model model_;
  std::unordered_map<std::int64_t, int> node_index_, section_index_, solid_section_index_, material_index_, curve_index_;
  std::vector<int> solid_section_spg_;  // per solid section: index into Model::spg_sections, -1 for hexahedra
  std::unordered_map<std::int64_t, std::vector<int>> node_sets_;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> part_sets_;
  struct PartHourglass {
    Hourglass hourglass;
    bool inherits_form = false;  // IHQ = 0: the *CONTROL_HOURGLASS type
  };
  std::unordered_map<std::int64_t, PartHourglass> hourglass_;
  std::vector<int> section_nip_;
  std::vector<const KeywordBlock*> section_blocks_;
  std::vector<PendingPart> pending_parts_;
  std::vector<PendingYieldCurve> pending_yield_curves_;
  std::vector<const KeywordBlock*> pending_contacts_;
  std::vector<std::int64_t> part_hourglass_;
  bool lobatto_ = false;
  Hourglass default_hourglass_;  // LS-DYNA's: IHQ = 1 (viscous), QM = 0.1
  std::vector<std::uint8_t> rigid_fixed_;         // per material: *MAT_RIGID constraint bits
  std::vector<const KeywordBlock*> pending_rigid_;  // extra nodes and nodal rigid bodies
  struct PendingRigidMotion {
    std::size_t motion;  // index into model_.prescribed
    const KeywordBlock* block;
    const CardRecord* card;
  };
  std::vector<PendingRigidMotion> pending_rigid_motions_;
  double bulk_quadratic_ = 1.5, bulk_linear_ = 0.06;  // *CONTROL_BULK_VISCOSITY Q1, Q2
};

}  // namespace

double Curve::value(double x) const {
  const std::size_t n = abscissa.size();
  if (n == 0) return 0.0;
  if (n == 1) return ordinate[0];
  std::size_t i = static_cast<std::size_t>(std::upper_bound(abscissa.begin(), abscissa.end(), x) - abscissa.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1);  // the segment [i-1, i]; end segments extend outward
  const double f = (x - abscissa[i - 1]) / (abscissa[i] - abscissa[i - 1]);
  return ordinate[i - 1] + f * (ordinate[i] - ordinate[i - 1]);
}

Model build_model(const keyword::Deck& deck, keyword::Diagnostics& diagnostics) {
  return Builder(deck, diagnostics).run();
}

}  // namespace solver
