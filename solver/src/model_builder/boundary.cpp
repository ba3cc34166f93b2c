// Model builder: boundary and initial conditions. *BOUNDARY_SPC_NODE/SET,
// *BOUNDARY_PRESCRIBED_MOTION_NODE/SET/RIGID (a rigid motion finds its body in rigid_bodies.cpp),
// *INITIAL_VELOCITY and *INITIAL_VELOCITY_NODE.

#include "builder.hpp"

namespace solver::detail {

void Builder::spc(const KeywordBlock& b) {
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

void Builder::prescribed(const KeywordBlock& b) {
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

void Builder::initial_velocity(const KeywordBlock& b) {
  const CardRecord& head = b.cards.front();
  if (b.cards.size() < 2) {
    error(b, head, "vx", "card 2 (the velocities) is missing");
    return;
  }
  const CardRecord& values = b.cards[1];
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

void Builder::initial_velocity_node(const KeywordBlock& b) {
  for (const CardRecord& c : b.cards) {
    if (c.integer("icid") != 0) error(b, c, "icid", "local coordinate systems are not supported");
    if (const int n = node_of(b, c, "nid"); n >= 0) {
      model_.initial_velocity[static_cast<std::size_t>(n)] = Vec3(c.real("vx"), c.real("vy"), c.real("vz"));
      model_.initial_angular_velocity[static_cast<std::size_t>(n)] = Vec3(c.real("vxr"), c.real("vyr"), c.real("vzr"));
    }
  }
}

}  // namespace solver::detail
