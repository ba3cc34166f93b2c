// Model builder: parts. *PART cards linked to their section, material and *HOURGLASS once all
// are read; the sections' integration rules and hourglass settings; each element's part.

#include "builder.hpp"

namespace solver::detail {

// *HOURGLASS IHQ = 0 takes the type of *CONTROL_HOURGLASS, read after all blocks are seen.
void Builder::hourglass(const KeywordBlock& b) {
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
HourglassForm Builder::hourglass_form(const KeywordBlock& b, const CardRecord& c, const char* field) {
  const std::int64_t ihq = c.integer(field);
  if (ihq >= 0 && ihq <= 3) return HourglassForm::viscous;
  if (ihq != 4 && ihq != 5)
    diagnostics_.warning(at(b, c), label(b), field,
                         "IHQ=" + std::to_string(ihq) + ": not a shell hourglass type; runs as the stiffness form (IHQ 4)");
  return HourglassForm::stiffness;
}

void Builder::parts(const KeywordBlock& b) {
  for (std::size_t i = 0; i + 1 < b.cards.size(); i += 2) {
    const CardRecord& data = b.cards[i + 1];
    Part p;
    p.id = data.integer("pid");
    p.heading = b.cards[i].text("heading");
    pending_parts_.push_back({p, &b, &data});
  }
}

void Builder::link_parts() {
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

// Each element's part, which must exist and have a section of the element's kind.
void Builder::link_elements(const std::unordered_map<std::int64_t, int>& part_index, keyword::MeshTable table, std::vector<int>& element_part) {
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

}  // namespace solver::detail
