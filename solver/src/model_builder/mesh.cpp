// Model builder: the mesh. *NODE (with its TC/RC constraints), *ELEMENT_SHELL(_THICKNESS) and
// *ELEMENT_SOLID rows resolved to node indices, *SET_NODE_LIST and *SET_PART_LIST, and the
// look-ups of a node or node set that other keywords name.

#include "builder.hpp"

#include <algorithm>
#include <array>
#include <unordered_set>

#include "solver/shell_bt.hpp"
#include "solver/solid_hex.hpp"

namespace solver::detail {

void Builder::nodes() {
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

std::uint8_t Builder::constraint_bits(int code) {
  static const std::uint8_t bits[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  return code >= 0 && code < 8 ? bits[code] : 0;
}

// The node row of corner k of element e (shells or solids); -1, reported, when it does not exist.
int Builder::corner_node(keyword::MeshTable table, std::size_t e, std::size_t k) {
  const bool shell = table == keyword::MeshTable::shells;
  const auto& elements = shell ? deck_.mesh().shells : deck_.mesh().solids;
  const std::size_t corners = shell ? 4 : 8;
  const std::int64_t id = elements.nodes[corners * e + k];
  auto it = node_index_.find(id);
  if (it != node_index_.end()) return it->second;
  diagnostics_.error(block_of(table, e), shell ? "*ELEMENT_SHELL" : "*ELEMENT_SOLID", numbered("n", k + 1),
                     (shell ? "shell " : "solid ") + std::to_string(elements.id[e]) + ": node " + std::to_string(id) +
                         (id == 0 ? " (blank)" : "") + " does not exist");
  return -1;
}

// Each element id once per element kind (LS-DYNA's rule): a second element of one id would be
// a second element where the user meant one, and its results would share the id.
void Builder::unique_element_ids(keyword::MeshTable table) {
  const bool shell = table == keyword::MeshTable::shells;
  const std::vector<std::int64_t>& ids = shell ? deck_.mesh().shells.id : deck_.mesh().solids.id;
  std::unordered_set<std::int64_t> seen;
  seen.reserve(ids.size());
  for (std::size_t e = 0; e < ids.size(); ++e)
    if (!seen.insert(ids[e]).second)
      diagnostics_.error(block_of(table, e), shell ? "*ELEMENT_SHELL" : "*ELEMENT_SOLID", "eid",
                         (shell ? "shell " : "solid ") + std::to_string(ids[e]) + " is defined twice");
}

void Builder::solids() {
  const auto& s = deck_.mesh().solids;
  unique_element_ids(keyword::MeshTable::solids);
  model_.solid_id = s.id;
  model_.solid_nodes.resize(s.size());
  model_.solid_part.assign(s.size(), -1);
  for (std::size_t e = 0; e < s.size(); ++e) {
    bool missing = false;
    std::array<Vec3, 8> x;
    for (std::size_t k = 0; k < 8; ++k) {
      const int n = corner_node(keyword::MeshTable::solids, e, k);
      missing |= n < 0;
      model_.solid_nodes[e][k] = n >= 0 ? n : 0;
      if (n >= 0) x[k] = model_.position[static_cast<std::size_t>(n)];  // a deck without nodes has no node 0 either
    }
    if (missing) continue;  // named by corner_node
    // A volume that is not positive is a mass that is not either: the run would start with a
    // negative total mass and end in a collapsed step. Said here, where the user can fix it.
    if (const double volume = hex_volume(x); !(volume > 0.0))
      diagnostics_.error(block_of(keyword::MeshTable::solids, e), "*ELEMENT_SOLID", "n1",
                         "solid " + std::to_string(s.id[e]) + " has volume " + std::to_string(volume) +
                             (volume < 0.0 ? ": it is inverted (N5-N8 on the wrong side of N1-N4, or the corners out of order)"
                                           : ": its corners are flat or coincide"));
  }
}

void Builder::shells() {
  const auto& s = deck_.mesh().shells;
  unique_element_ids(keyword::MeshTable::shells);
  model_.shell_id = s.id;
  model_.shell_nodes.resize(s.size());
  model_.shell_part.assign(s.size(), -1);
  model_.shell_thickness.assign(s.size(), 0.0);
  for (std::size_t e = 0; e < s.size(); ++e) {
    bool missing = false;
    for (std::size_t k = 0; k < 4; ++k) {
      const int n = corner_node(keyword::MeshTable::shells, e, k);
      if (n < 0) missing = true;
      model_.shell_nodes[e][k] = n >= 0 ? n : 0;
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
    if (!missing && (c[0] == c[1] || c[0] == c[2] || c[1] == c[2] || c[0] == c[3] || c[1] == c[3])) {
      diagnostics_.error(block_of(keyword::MeshTable::shells, e), "*ELEMENT_SHELL", "n1",
                         "shell " + std::to_string(s.id[e]) + " repeats a node (only N3 = N4, a triangle, may)");
    } else if (!missing) {
      // Zero area (corners on a line, or two at one place): no mass, no step.
      std::array<Vec3, 4> x;
      double longest = 0.0;
      for (std::size_t k = 0; k < 4; ++k) x[k] = model_.position[static_cast<std::size_t>(c[k])];
      for (std::size_t k = 0; k < 4; ++k) longest = std::max(longest, (x[(k + 1) % 4] - x[k]).squaredNorm());
      if (!(shell_area(x) > 1e-12 * longest))
        diagnostics_.error(block_of(keyword::MeshTable::shells, e), "*ELEMENT_SHELL", "n1",
                           "shell " + std::to_string(s.id[e]) + " has no area: its corners lie on a line or at one point");
    }
  }
}

void Builder::node_set(const KeywordBlock& b) {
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

void Builder::part_set(const KeywordBlock& b) {
  const CardRecord* head = main_card(b);
  std::vector<std::int64_t> parts;
  for (const CardRecord& c : b.cards)
    if (&c != head && c.schema().field_index("pid1") >= 0)
      for (int k = 1; k <= 8; ++k)
        if (c.has(numbered("pid", static_cast<std::size_t>(k)))) parts.push_back(c.integer(numbered("pid", static_cast<std::size_t>(k))));
  if (!part_sets_.emplace(head->integer("sid"), std::move(parts)).second)
    error(b, *head, "sid", "part set " + std::to_string(head->integer("sid")) + " is defined twice");
}

const std::vector<int>* Builder::nodes_of_set(const KeywordBlock& b, const CardRecord& c, const char* field) {
  auto it = node_sets_.find(c.integer(field));
  if (it == node_sets_.end()) {
    error(b, c, field, "node set " + std::to_string(c.integer(field)) + " does not exist");
    return nullptr;
  }
  return &it->second;
}

int Builder::node_of(const KeywordBlock& b, const CardRecord& c, const char* field) {
  auto it = node_index_.find(c.integer(field));
  if (it == node_index_.end()) {
    error(b, c, field, "node " + std::to_string(c.integer(field)) + " does not exist");
    return -1;
  }
  return it->second;
}

}  // namespace solver::detail
