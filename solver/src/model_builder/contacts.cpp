// Model builder: contacts. *CONTACT_AUTOMATIC_SINGLE_SURFACE, kept until the parts are known
// (its SSID names parts or part sets), then turned into ContactDefinitions.

#include <variant>

#include "builder.hpp"

namespace solver::detail {

// Contacts are built after the parts (their part sets name parts by id): kept until then.
void Builder::contact(const KeywordBlock& b) { pending_contacts_.push_back(&b); }

void Builder::link_contacts(const std::unordered_map<std::int64_t, int>& part_index) {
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

}  // namespace solver::detail
