// Model builder: the two-scale keywords. *CONTROL_TWOSCALE is read in the second pass;
// *TWOSCALE_MESO_DOMAIN and *TWOSCALE_COUPLING_SHELL are kept until parts, elements and rigid
// bodies are known, then checked against them: a meso domain holds solid parts that share no
// node with the rest of the model, and its coupling points are its own nodes, free of other
// constraints.

#include <algorithm>

#include "builder.hpp"

namespace solver::detail {

void Builder::control_two_scale(const KeywordBlock& b) {
  const CardRecord& c = b.cards.front();
  TwoScaleControl& t = model_.two_scale;
  t.meso_time_step_scale = c.real("tssfm");
  t.most_substeps = static_cast<int>(c.integer("nsmax"));
  t.fixed_substeps = static_cast<int>(c.integer("nsfix"));
  t.distribution = static_cast<int>(c.integer("dist"));
  t.particle_step_floor = c.real("msfac");
  t.particle_mass_budget = c.real("msmax");
  if (t.meso_time_step_scale < 0.0 || t.meso_time_step_scale > 1.0) error(b, c, "tssfm", "the meso time-step scale factor must lie in [0, 1]");
  if (t.most_substeps < 1) error(b, c, "nsmax", "the largest subcycle ratio must be at least 1");
  if (t.fixed_substeps < 0) error(b, c, "nsfix", "a fixed subcycle ratio must be 0 (automatic) or positive");
  if (t.distribution != 0 && t.distribution != 1) error(b, c, "dist", "DIST must be 0 (by cost) or 1 (round robin)");
  if (t.particle_step_floor < 0.0 || t.particle_step_floor >= 1.0)
    error(b, c, "msfac", "the particles' step floor must lie in [0, 1) (a fraction of their step at the start; 0: off)");
  if (t.particle_mass_budget < 0.0) error(b, c, "msmax", "the mass budget must not be negative (a fraction of the meso domain's mass)");
}

// The part indices of the part set in field `field`; a missing set or part is an error there.
std::vector<int> Builder::parts_of_set(const KeywordBlock& b, const CardRecord& c, const char* field,
                                       const std::unordered_map<std::int64_t, int>& part_index) {
  std::vector<int> parts;
  auto set = part_sets_.find(c.integer(field));
  if (set == part_sets_.end()) {
    error(b, c, field, "part set " + std::to_string(c.integer(field)) + " does not exist");
    return parts;
  }
  for (std::int64_t id : set->second) {
    auto it = part_index.find(id);
    if (it == part_index.end()) error(b, c, field, "part " + std::to_string(id) + " of the set does not exist");
    else parts.push_back(it->second);
  }
  return parts;
}

void Builder::link_two_scale() {
  if (pending_meso_domains_.empty() && pending_couplings_.empty()) return;
  std::unordered_map<std::int64_t, int> part_index, domain_index;
  for (std::size_t p = 0; p < model_.parts.size(); ++p) part_index.emplace(model_.parts[p].id, static_cast<int>(p));
  std::vector<int> domain_of_part(model_.parts.size(), -1);
  for (const KeywordBlock* block : pending_meso_domains_) {
    const KeywordBlock& b = *block;
    const CardRecord& c = *main_card(b);
    MesoDomainDefinition d;
    d.id = c.integer("did");
    d.time_step_scale = c.real("tssfm");
    d.rank = static_cast<int>(c.integer("rank"));
    if (d.time_step_scale < 0.0 || d.time_step_scale > 1.0) error(b, c, "tssfm", "the meso time-step scale factor must lie in [0, 1]");
    if (d.rank < 0) error(b, c, "rank", "RANK must be 0 (automatic) or a rank number");
    if (!domain_index.emplace(d.id, static_cast<int>(model_.meso_domains.size())).second)
      error(b, c, "did", "meso domain " + std::to_string(d.id) + " is defined twice");
    for (int p : parts_of_set(b, c, "psid", part_index)) {
      const Part& part = model_.parts[static_cast<std::size_t>(p)];
      int& owner = domain_of_part[static_cast<std::size_t>(p)];
      const std::string name = "part " + std::to_string(part.id);
      const bool rigid = part.material >= 0 && model_.material_rigid[static_cast<std::size_t>(part.material)];  // -1: named by link_parts
      if (part.solid_section < 0 && !rigid)
        error(b, c, "psid", name + " is not a solid part: a meso domain holds hexahedra, SPG particles and rigid parts");
      else if (owner == static_cast<int>(model_.meso_domains.size()))
        continue;  // listed twice in this domain's own set: still one part of it
      else if (owner >= 0)
        error(b, c, "psid", name + " is already in meso domain " + std::to_string(model_.meso_domains[static_cast<std::size_t>(owner)].id));
      else
        owner = static_cast<int>(model_.meso_domains.size()), d.parts.push_back(p);
    }
    model_.meso_domains.push_back(std::move(d));
  }
  // A surface-to-surface contact lies in one scale: all its parts in one meso domain, or none.
  for (std::size_t k = 0; k < model_.contacts.size(); ++k) {
    const ContactDefinition& contact = model_.contacts[k];
    if (contact.second_parts.empty()) continue;
    const int first = domain_of_part[static_cast<std::size_t>(contact.parts.front())];
    auto elsewhere = [&](int p) { return domain_of_part[static_cast<std::size_t>(p)] != first; };
    if (std::any_of(contact.parts.begin(), contact.parts.end(), elsewhere) ||
        std::any_of(contact.second_parts.begin(), contact.second_parts.end(), elsewhere))
      error(*contact_blocks_[k], *main_card(*contact_blocks_[k]), "msid",
            "the contact's parts are in different scales or meso domains: a contact acts within one domain");
  }
  // Every node belongs to at most one domain (the macro model is domain -1): the scales meet only
  // through the coupling, never through a shared node.
  const int unset = -2;
  std::vector<int> domain_of_node(model_.n_nodes(), unset);
  auto claim = [&](int node, int domain, const char* kind, std::int64_t element) {
    int& owner = domain_of_node[static_cast<std::size_t>(node)];
    if (owner == unset) owner = domain;
    else if (owner != domain) {
      const int meso = std::max(owner, domain);
      diagnostics_.error(deck_start(), "*TWOSCALE_MESO_DOMAIN", "psid",
                         "node " + std::to_string(model_.node_id[static_cast<std::size_t>(node)]) + " (" + kind + " " +
                             std::to_string(element) + ") is shared by meso domain " +
                             std::to_string(model_.meso_domains[static_cast<std::size_t>(meso)].id) +
                             " and another domain: the scales may meet only through a coupling");
      owner = domain;
    }
  };
  for (std::size_t e = 0; e < model_.n_shells(); ++e)
    for (int n : model_.shell_nodes[e])
      if (model_.shell_part[e] >= 0) claim(n, domain_of_part[static_cast<std::size_t>(model_.shell_part[e])], "shell", model_.shell_id[e]);
  for (std::size_t e = 0; e < model_.n_solids(); ++e)
    for (int n : model_.solid_nodes[e])
      if (model_.solid_part[e] >= 0) claim(n, domain_of_part[static_cast<std::size_t>(model_.solid_part[e])], "solid", model_.solid_id[e]);
  // A rigid body lies in one domain; nodes only it holds (extra nodes) follow it there.
  for (const RigidBodyDefinition& body : model_.rigid_bodies) {
    int domain = unset;
    for (int n : body.nodes)
      if (domain_of_node[static_cast<std::size_t>(n)] != unset) domain = domain_of_node[static_cast<std::size_t>(n)];
    for (int n : body.nodes) claim(n, domain == unset ? -1 : domain, "rigid body", body.id);
  }
  // A fastener contact acts within one domain: its nodes lie where its fastener does.
  for (const FastenerContactDefinition& contact : model_.fastener_contacts) {
    if (contact.rigid_body < 0) continue;
    const RigidBodyDefinition& body = model_.rigid_bodies[static_cast<std::size_t>(contact.rigid_body)];
    if (body.nodes.empty()) continue;
    const int domain = domain_of_node[static_cast<std::size_t>(body.nodes.front())];
    for (int n : contact.nodes)
      if (domain_of_node[static_cast<std::size_t>(n)] != domain) {
        diagnostics_.error(deck_start(), "*TWOSCALE_FASTENER_CONTACT", "nsid",
                           "node " + std::to_string(model_.node_id[static_cast<std::size_t>(n)]) + " is not in the domain of fastener part " +
                               std::to_string(body.id) + ": a fastener touches only nodes of its own meso domain");
        break;
      }
  }

  for (const KeywordBlock* block : pending_couplings_) {
    const KeywordBlock& b = *block;
    const CardRecord& c = *main_card(b);
    ShellCouplingDefinition d;
    d.id = c.integer("cid");
    const keyword::SourceLocation location = at(b, c);
    d.where = location.file + ":" + std::to_string(location.line);
    d.tolerance = c.real("tol");
    d.offsets = c.integer("irot") == 1;
    d.follow_thickness = c.integer("ithk") == 1;
    if (c.integer("irot") != 0 && c.integer("irot") != 1) error(b, c, "irot", "IROT must be 0 (translations only) or 1 (offsets along the director)");
    if (c.integer("ithk") != 0 && c.integer("ithk") != 1) error(b, c, "ithk", "ITHK must be 0 (fixed offsets) or 1 (offsets follow the thickness)");
    if (d.tolerance < 0.0) error(b, c, "tol", "the projection tolerance must not be negative");
    auto domain = domain_index.find(c.integer("did"));
    if (domain == domain_index.end()) error(b, c, "did", "meso domain " + std::to_string(c.integer("did")) + " does not exist");
    else d.domain = domain->second;
    for (int p : parts_of_set(b, c, "ssid", part_index)) {
      const std::string name = "part " + std::to_string(model_.parts[static_cast<std::size_t>(p)].id);
      if (model_.parts[static_cast<std::size_t>(p)].section < 0) error(b, c, "ssid", name + " is not a shell part");
      else if (domain_of_part[static_cast<std::size_t>(p)] >= 0) error(b, c, "ssid", name + " is in a meso domain: host shells belong to the macro model");
      else d.shell_parts.push_back(p);
    }
    if (c.integer("nsid") != 0) {
      if (const std::vector<int>* nodes = nodes_of_set(b, c, "nsid")) d.nodes = *nodes;
      std::sort(d.nodes.begin(), d.nodes.end());
      d.nodes.erase(std::unique(d.nodes.begin(), d.nodes.end()), d.nodes.end());
      for (int n : d.nodes) {
        const auto i = static_cast<std::size_t>(n);
        const std::string name = "node " + std::to_string(model_.node_id[i]);
        if (d.domain >= 0 && domain_of_node[i] != d.domain) error(b, c, "nsid", name + " is not a node of the meso domain's elements");
        else if (model_.fixed[i] != 0) error(b, c, "nsid", name + " has an SPC: a coupling point moves with its shell only");
      }
    }
    if (const std::size_t next = index_of(b, c) + 1; next < b.cards.size()) {
      const CardRecord& times = b.cards[next];
      if (times.real("start") != 0.0 || times.real("end") != 1e20)
        error(b, times, times.real("start") != 0.0 ? "start" : "end",
              "START/END other than the whole run are not supported yet: a coupling acts from the start to the end");
    }
    model_.shell_couplings.push_back(std::move(d));
  }
  // Mass scaling would put mass back on the coupling points, which the coupling moves to the shells.
  if (!model_.meso_domains.empty() && model_.mass_scaling_step != 0.0)
    diagnostics_.error(deck_start(), "*CONTROL_TIMESTEP", "dt2ms", "mass scaling (DT2MS) with meso domains is not supported yet");
  // Coupling points under another constraint would be driven twice.
  for (const PrescribedMotion& motion : model_.prescribed)
    for (int n : motion.nodes)
      if (domain_of_node[static_cast<std::size_t>(n)] >= 0)
        for (const ShellCouplingDefinition& coupling : model_.shell_couplings)
          if (std::binary_search(coupling.nodes.begin(), coupling.nodes.end(), n))
            diagnostics_.error(deck_start(), "*TWOSCALE_COUPLING_SHELL", "nsid",
                               "node " + std::to_string(model_.node_id[static_cast<std::size_t>(n)]) +
                                   " is a coupling point and has a prescribed motion");
}

}  // namespace solver::detail
