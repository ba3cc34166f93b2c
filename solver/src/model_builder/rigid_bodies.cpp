// Model builder: rigid bodies. One body per *MAT_RIGID part, the nodes that
// *CONSTRAINED_EXTRA_NODES_SET/NODE add to it, *CONSTRAINED_NODAL_RIGID_BODY, the bodies of
// *BOUNDARY_PRESCRIBED_MOTION_RIGID, and the checks that a node belongs to one body and carries no
// constraint of its own.

#include <algorithm>

#include "builder.hpp"

namespace solver::detail {

// Rigid bodies: one per *MAT_RIGID part (its elements' nodes), plus extra nodes, plus nodal
// rigid bodies. A node may belong to one body only.
void Builder::link_rigid_bodies() {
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
        diagnostics_.error(deck_start(), "*MAT_RIGID", "",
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
    diagnostics_.error(deck_start(), "*MAT_RIGID", "",
                       "node " + std::to_string(model_.node_id[n]) + " of rigid body " + std::to_string(body.id) +
                           " has an SPC or a prescribed motion: constrain the body (*MAT_RIGID CMO, CON1, CON2) instead");
  }
}

}  // namespace solver::detail
