#include "jointgen/shell_surface.hpp"

#include <unordered_map>

#include <fmt/format.h>

namespace jointgen {

ShellSurface shell_surface(const keyword::Deck& deck, std::vector<std::string>& problems) {
  ShellSurface s;
  const keyword::MeshArrays& mesh = deck.mesh();
  std::unordered_map<std::int64_t, int> node_index;
  for (std::size_t n = 0; n < mesh.nodes.id.size(); ++n) {
    node_index.emplace(mesh.nodes.id[n], static_cast<int>(n));
    s.nodes.push_back({mesh.nodes.xyz[3 * n], mesh.nodes.xyz[3 * n + 1], mesh.nodes.xyz[3 * n + 2]});
  }
  // Thickness per part: *PART SECID -> *SECTION_SHELL T1 (its second card follows the first).
  std::unordered_map<std::int64_t, double> section_thickness, part_thickness;
  for (const keyword::KeywordBlock& b : deck.blocks()) {
    if (!b.known() || b.resolved.schema->name != "SECTION_SHELL") continue;
    std::int64_t id = 0;
    for (const keyword::CardRecord& c : b.cards) {
      if (c.schema().field_index("secid") >= 0) id = c.integer("secid");
      else if (c.schema().field_index("t1") >= 0) section_thickness[id] = c.real("t1");
    }
  }
  for (const keyword::KeywordBlock& b : deck.blocks()) {
    if (!b.known() || b.resolved.schema->name != "PART") continue;
    for (const keyword::CardRecord& c : b.cards)
      if (c.schema().field_index("pid") >= 0) {
        auto it = section_thickness.find(c.integer("secid"));
        if (it != section_thickness.end()) part_thickness[c.integer("pid")] = it->second;
      }
  }
  const keyword::ElementArrays& shells = mesh.shells;
  for (std::size_t e = 0; e < shells.size(); ++e) {
    std::array<int, 4> corners{};
    bool found = true;
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int64_t id = shells.nodes[4 * e + k] != 0 ? shells.nodes[4 * e + k] : shells.nodes[4 * e + 2];  // blank N4: a triangle
      auto it = node_index.find(id);
      if (it == node_index.end()) found = false;
      else corners[k] = it->second;
    }
    // The element's own thickness (*ELEMENT_SHELL_THICKNESS, 0: its section's), else its part's section's T1.
    const std::string shell = "shell " + std::to_string(shells.id[e]);
    const double own = shells.thickness.empty() ? 0.0 : shells.thickness[4 * e];
    const auto section = part_thickness.find(shells.part[e]);
    const double t = own != 0.0 ? own : section != part_thickness.end() ? section->second : 0.0;
    if (!found) problems.push_back(shell + ": a node does not exist");
    else if (own < 0.0) problems.push_back(fmt::format("{}: negative thickness {:g} (*ELEMENT_SHELL_THICKNESS)", shell, own));
    else if (own == 0.0 && section == part_thickness.end()) problems.push_back(shell + ": no thickness (its part has no *SECTION_SHELL)");
    else if (!(t > 0.0)) problems.push_back(fmt::format("{}: its section's thickness T1 is {:g}, not positive", shell, t));
    if (!found || !(t > 0.0)) continue;
    s.elements.push_back(corners), s.element_id.push_back(shells.id[e]), s.part.push_back(shells.part[e]), s.thickness.push_back(t);
  }
  return s;
}

}  // namespace jointgen
