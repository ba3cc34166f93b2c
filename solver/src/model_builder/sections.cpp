// Model builder: sections. *SECTION_SHELL (ELFORM 2, thickness, NIP), *SECTION_SOLID (ELFORM 1)
// and *SECTION_SOLID_SPG (ELFORM 47 with its two SPG cards: kernel and bond failure).

#include "builder.hpp"

namespace solver::detail {

void Builder::section(const KeywordBlock& b) {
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

void Builder::solid_section(const KeywordBlock& b) {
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
int Builder::spg_section(const KeywordBlock& b, const CardRecord& kernel, const CardRecord& failure) {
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
  // The Eulerian kernel (neighbours and weights of the current positions) was measured to carry a
  // quarter of the bilinear force of a block in uniaxial tension at 1 % strain, softening as it
  // was pulled (tensile instability that the smoothing does not hold): refused rather than run.
  if (type == 1)
    error(b, kernel, "kernel", "KERNEL=1 (Eulerian) is not supported: it does not carry the load of a block in uniaxial tension; use 0 (updated Lagrangian) or 2 (pseudo-Lagrangian)");
  else if (type < 0 || type > 2) error(b, kernel, "kernel", "KERNEL must be 0 (updated Lagrangian) or 2 (pseudo-Lagrangian)");
  const std::int64_t smstep = kernel.integer("smstep");
  s.update_interval = smstep > 0 ? static_cast<int>(smstep) : (type == 2 ? 30 : 15);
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
  model_.spg_sections.push_back(s);
  return static_cast<int>(model_.spg_sections.size()) - 1;
}

}  // namespace solver::detail
