// Model builder: contacts. *CONTACT_AUTOMATIC_SINGLE_SURFACE and _SURFACE_TO_SURFACE, kept until
// the parts are known (SSID and MSID name parts or part sets), then turned into ContactDefinitions;
// *TWOSCALE_FASTENER_CONTACT, kept until the rigid bodies are known (its PID names one).

#include <algorithm>
#include <cctype>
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
    // A surface's parts from its id and type fields (SSID/SSTYP or MSID/MSTYP).
    auto surface = [&](const char* id_field, const char* type_field, std::vector<int>& parts) {
      const std::int64_t id = c1->integer(id_field), type = c1->integer(type_field);
      auto add_part = [&](std::int64_t pid) {
        auto it = part_index.find(pid);
        if (it == part_index.end()) error(b, *c1, id_field, "part " + std::to_string(pid) + " does not exist");
        else parts.push_back(it->second);
      };
      if (id == 0 || type == 5) {
        for (std::size_t p = 0; p < model_.parts.size(); ++p) parts.push_back(static_cast<int>(p));
      } else if (type == 2) {
        auto it = part_sets_.find(id);
        if (it == part_sets_.end()) error(b, *c1, id_field, "part set " + std::to_string(id) + " does not exist");
        else for (std::int64_t pid : it->second) add_part(pid);
      } else if (type == 3) {
        add_part(id);
      } else {
        std::string name(type_field);
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return static_cast<char>(std::toupper(ch)); });
        error(b, *c1, type_field, name + "=" + std::to_string(type) + " is not supported (2 part set, 3 part, 5 all, or an id of 0)");
      }
    };
    surface("ssid", "sstyp", d.parts);
    if (b.name.find("SURFACE_TO_SURFACE") != std::string::npos) {
      if (c1->integer("ssid") == 0 || c1->integer("msid") == 0)
        error(b, *c1, c1->integer("ssid") == 0 ? "ssid" : "msid", "a surface-to-surface contact needs both surfaces (SSID and MSID)");
      else surface("msid", "mstyp", d.second_parts);
      for (int p : d.parts)
        if (std::find(d.second_parts.begin(), d.second_parts.end(), p) != d.second_parts.end()) {
          error(b, *c1, "msid", "part " + std::to_string(model_.parts[static_cast<std::size_t>(p)].id) + " is on both surfaces");
          break;
        }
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
    if (d.parts.empty()) continue;  // reported above
    model_.contacts.push_back(std::move(d));
    contact_blocks_.push_back(&b);
  }
}

void Builder::link_fastener_contacts() {
  for (const KeywordBlock* block : pending_fastener_contacts_) {
    const KeywordBlock& b = *block;
    const CardRecord* c1 = main_card(b);
    const std::size_t first = index_of(b, *c1);
    if (first + 2 >= b.cards.size()) {
      error(b, *c1, "pid", "*TWOSCALE_FASTENER_CONTACT needs its three cards (ids, axis, shape)");
      continue;
    }
    const CardRecord& axis_card = b.cards[first + 1];
    const CardRecord& shape = b.cards[first + 2];
    FastenerContactDefinition d;
    const std::int64_t pid = c1->integer("pid");
    const auto body = std::find_if(model_.rigid_bodies.begin(), model_.rigid_bodies.end(),
                                   [&](const RigidBodyDefinition& r) { return r.id == pid; });
    if (body == model_.rigid_bodies.end()) error(b, *c1, "pid", "part " + std::to_string(pid) + " is not a rigid body (*MAT_RIGID)");
    else d.rigid_body = static_cast<int>(body - model_.rigid_bodies.begin());
    if (const std::vector<int>* nodes = nodes_of_set(b, *c1, "nsid")) {
      d.nodes = *nodes;
      std::sort(d.nodes.begin(), d.nodes.end());
      d.nodes.erase(std::unique(d.nodes.begin(), d.nodes.end()), d.nodes.end());
      if (body != model_.rigid_bodies.end())
        for (int n : d.nodes)
          if (std::binary_search(body->nodes.begin(), body->nodes.end(), n)) {
            error(b, *c1, "nsid", "node " + std::to_string(model_.node_id[static_cast<std::size_t>(n)]) +
                                      " belongs to the fastener itself (a node cannot touch the body it moves with)");
            break;
          }
    }
    d.friction = c1->real("fric");
    d.penalty_scale = c1->real("sfs") > 0.0 ? c1->real("sfs") : 1.0;
    if (d.friction < 0.0) error(b, *c1, "fric", "the friction coefficient must not be negative");
    d.preload = c1->real("preload"), d.preload_time = c1->real("tpre");
    if (d.preload < 0.0) error(b, *c1, "preload", "the preload must not be negative");
    else if (d.preload > 0.0 && !(d.preload_time > 0.0)) error(b, *c1, "tpre", "a preload needs the time (TPRE > 0) it is applied over");
    d.point = Vec3(axis_card.real("xc"), axis_card.real("yc"), axis_card.real("zc"));
    d.axis = Vec3(axis_card.real("ax"), axis_card.real("ay"), axis_card.real("az"));
    if (!(d.axis.norm() > 0.0)) error(b, axis_card, "az", "the fastener's axis (AX, AY, AZ) must not be zero");
    else d.axis.normalize();
    d.shank_radius = shape.real("rs"), d.shank_start = shape.real("zs1"), d.shank_end = shape.real("zs2");
    d.head_radius = shape.real("rh"), d.head_face = shape.real("zh");
    d.nut_radius = shape.real("rn"), d.nut_face = shape.real("zn");
    d.edge_radius = shape.real("re");
    if (!(d.shank_radius > 0.0)) error(b, shape, "rs", "the shank radius must be positive");
    if (!(d.shank_end > d.shank_start)) error(b, shape, "zs2", "the shank must end (ZS2) beyond where it starts (ZS1)");
    if (d.head_radius < 0.0 || d.nut_radius < 0.0) error(b, shape, d.head_radius < 0.0 ? "rh" : "rn", "a radius must not be negative");
    if (d.head_radius > 0.0 && !(d.head_face > d.shank_start && d.head_face < d.shank_end))
      error(b, shape, "zh", "the head's bearing face (ZH) must lie between the shank's ends");
    if (d.preload > 0.0 && !(d.nut_radius > 0.0)) error(b, *c1, "preload", "a preload needs a nut (RN > 0) to draw");
    if (d.nut_radius > 0.0 && !(d.nut_face > d.shank_start && d.nut_face < d.shank_end && (d.head_radius <= 0.0 || d.nut_face > d.head_face)))
      error(b, shape, "zn", "the nut's bearing face (ZN) must lie between the head's face and the shank's end");
    // A rounded rim fits inside the face it rounds and the part it belongs to.
    const double head_height = d.head_face - d.shank_start, nut_height = d.shank_end - d.nut_face;
    if (d.edge_radius < 0.0) error(b, shape, "re", "the bearing faces' edge radius must not be negative");
    else if (d.edge_radius > 0.0 && ((d.head_radius > 0.0 && d.edge_radius > std::min(d.head_radius - d.shank_radius, head_height)) ||
                                     (d.nut_radius > 0.0 && d.edge_radius > std::min(d.nut_radius - d.shank_radius, nut_height))))
      error(b, shape, "re", "the edge radius " + std::to_string(d.edge_radius) +
                                " is larger than the bearing face (radius less the shank's) or the head or nut's height");
    model_.fastener_contacts.push_back(std::move(d));
  }
}

}  // namespace solver::detail
