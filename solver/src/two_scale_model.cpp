#include "solver/two_scale_model.hpp"

#include <algorithm>

namespace solver {
namespace {

// The part of `whole` in `domain` (-1: macro) by `domain_of_node`: its nodes, the elements whose
// first node is in it (the builder checked that an element's nodes all are), rigid bodies and
// their fastener contacts, motions and history nodes; `local_node` gets the nodes' new indices.
DomainModel extract(const Model& whole, const std::vector<int>& domain_of_node, int domain, std::vector<int>& local_node) {
  DomainModel out;
  Model& m = out.model;
  // Everything that is not per node or per element: properties, controls, output intervals.
  m.title = whole.title;
  m.parts = whole.parts, m.sections = whole.sections, m.section_id = whole.section_id;
  m.solid_sections = whole.solid_sections, m.solid_section_id = whole.solid_section_id;
  m.spg_sections = whole.spg_sections, m.materials = whole.materials, m.material_id = whole.material_id;
  m.curves = whole.curves, m.material_rigid = whole.material_rigid;
  m.end_time = whole.end_time, m.end_cycle = whole.end_cycle, m.time_step_scale = whole.time_step_scale;
  m.thickness_update = whole.thickness_update, m.mass_scaling_step = whole.mass_scaling_step;
  m.output.glstat = whole.output.glstat, m.output.nodout = whole.output.nodout;
  m.output.bndout = whole.output.bndout, m.output.d3plot = whole.output.d3plot;
  // A single-surface contact is the shells' (macro); a surface-to-surface one acts where its
  // parts are (the builder checked they are in one place).
  for (const ContactDefinition& contact : whole.contacts) {
    int owner = -1;
    if (!contact.second_parts.empty())
      for (std::size_t d = 0; d < whole.meso_domains.size(); ++d) {
        const auto& parts = whole.meso_domains[d].parts;
        if (std::find(parts.begin(), parts.end(), contact.parts.front()) != parts.end()) owner = static_cast<int>(d);
      }
    if (owner == domain) m.contacts.push_back(contact);
  }
  for (std::size_t n = 0; n < whole.n_nodes(); ++n) {
    if (domain_of_node[n] != domain) continue;
    local_node[n] = static_cast<int>(out.node.size());
    out.node.push_back(static_cast<int>(n));
    m.node_id.push_back(whole.node_id[n]);
    m.position.push_back(whole.position[n]);
    m.fixed.push_back(whole.fixed[n]);
    m.initial_velocity.push_back(whole.initial_velocity[n]);
    m.initial_angular_velocity.push_back(whole.initial_angular_velocity[n]);
  }
  auto local = [&](int n) { return local_node[static_cast<std::size_t>(n)]; };
  for (std::size_t e = 0; e < whole.n_shells(); ++e) {
    if (domain_of_node[static_cast<std::size_t>(whole.shell_nodes[e][0])] != domain) continue;
    std::array<int, 4> nodes;
    for (std::size_t k = 0; k < 4; ++k) nodes[k] = local(whole.shell_nodes[e][k]);
    m.shell_id.push_back(whole.shell_id[e]), m.shell_nodes.push_back(nodes);
    m.shell_part.push_back(whole.shell_part[e]), m.shell_thickness.push_back(whole.shell_thickness[e]);
  }
  for (std::size_t e = 0; e < whole.n_solids(); ++e) {
    if (domain_of_node[static_cast<std::size_t>(whole.solid_nodes[e][0])] != domain) continue;
    std::array<int, 8> nodes;
    for (std::size_t k = 0; k < 8; ++k) nodes[k] = local(whole.solid_nodes[e][k]);
    m.solid_id.push_back(whole.solid_id[e]), m.solid_nodes.push_back(nodes), m.solid_part.push_back(whole.solid_part[e]);
  }
  std::vector<int> body_index(whole.rigid_bodies.size(), -1);
  for (std::size_t r = 0; r < whole.rigid_bodies.size(); ++r) {
    const RigidBodyDefinition& body = whole.rigid_bodies[r];
    if (body.nodes.empty() || domain_of_node[static_cast<std::size_t>(body.nodes.front())] != domain) continue;
    RigidBodyDefinition copy = body;
    for (int& n : copy.nodes) n = local(n);
    body_index[r] = static_cast<int>(m.rigid_bodies.size());
    m.rigid_bodies.push_back(std::move(copy));
  }
  for (const FastenerContactDefinition& contact : whole.fastener_contacts) {  // with their fastener
    if (body_index[static_cast<std::size_t>(contact.rigid_body)] < 0) continue;
    FastenerContactDefinition copy = contact;
    copy.rigid_body = body_index[static_cast<std::size_t>(contact.rigid_body)];
    copy.nodes.clear();
    for (int n : contact.nodes)
      if (domain_of_node[static_cast<std::size_t>(n)] == domain) copy.nodes.push_back(local(n));
    m.fastener_contacts.push_back(std::move(copy));
  }
  for (std::size_t p = 0; p < whole.prescribed.size(); ++p) {
    PrescribedMotion motion = whole.prescribed[p];
    if (motion.rigid_body >= 0) {
      motion.rigid_body = body_index[static_cast<std::size_t>(motion.rigid_body)];
      if (motion.rigid_body < 0) continue;
    } else {
      std::vector<int> nodes;
      for (int n : motion.nodes)
        if (domain_of_node[static_cast<std::size_t>(n)] == domain) nodes.push_back(local(n));
      if (nodes.empty()) continue;
      motion.nodes = std::move(nodes);
    }
    out.prescribed.push_back(static_cast<int>(p));
    m.prescribed.push_back(std::move(motion));
  }
  for (int n : whole.output.history_nodes)
    if (domain_of_node[static_cast<std::size_t>(n)] == domain) m.output.history_nodes.push_back(local(n));
  return out;
}

}  // namespace

TwoScaleModel split_two_scale(const Model& whole) {
  TwoScaleModel split;
  split.domain_of_node.assign(whole.n_nodes(), -1);
  split.local_node.assign(whole.n_nodes(), -1);
  if (whole.meso_domains.empty()) {  // one domain: the whole model itself, not a copy
    for (std::size_t n = 0; n < whole.n_nodes(); ++n) split.local_node[n] = static_cast<int>(n);
    split.macro.node = split.local_node;
    for (std::size_t p = 0; p < whole.prescribed.size(); ++p) split.macro.prescribed.push_back(static_cast<int>(p));
    split.macro_is_whole = true;
    return split;
  }
  std::vector<int> domain_of_part(whole.parts.size(), -1);
  for (std::size_t d = 0; d < whole.meso_domains.size(); ++d)
    for (int p : whole.meso_domains[d].parts) domain_of_part[static_cast<std::size_t>(p)] = static_cast<int>(d);
  for (std::size_t e = 0; e < whole.n_solids(); ++e)
    for (int n : whole.solid_nodes[e]) split.domain_of_node[static_cast<std::size_t>(n)] = domain_of_part[static_cast<std::size_t>(whole.solid_part[e])];
  for (const RigidBodyDefinition& body : whole.rigid_bodies) {
    int domain = -1;
    for (int n : body.nodes) domain = std::max(domain, split.domain_of_node[static_cast<std::size_t>(n)]);
    for (int n : body.nodes) split.domain_of_node[static_cast<std::size_t>(n)] = domain;
  }
  split.macro = extract(whole, split.domain_of_node, -1, split.local_node);
  for (std::size_t d = 0; d < whole.meso_domains.size(); ++d)
    split.meso.push_back(extract(whole, split.domain_of_node, static_cast<int>(d), split.local_node));
  return split;
}

}  // namespace solver
