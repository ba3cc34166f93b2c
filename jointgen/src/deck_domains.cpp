#include "jointgen/deck_domains.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>

namespace jointgen {

std::vector<DomainInDeck> domains_in_deck(const keyword::Deck& deck) {
  std::map<std::int64_t, std::vector<std::int64_t>> part_sets;
  std::vector<std::pair<std::int64_t, std::int64_t>> domains;  // id, part set
  for (const keyword::KeywordBlock& b : deck.blocks()) {
    if (!b.known() || b.cards.empty()) continue;
    const std::string& name = b.resolved.schema->name;
    if (name == "SET_PART_LIST") {
      std::vector<std::int64_t>& parts = part_sets[b.cards.front().integer("sid")];
      for (const keyword::CardRecord& c : b.cards)
        if (c.schema().field_index("pid1") >= 0)
          for (int k = 1; k <= 8; ++k)
            if (const std::string field = "pid" + std::to_string(k); c.has(field)) parts.push_back(c.integer(field));
    } else if (name == "TWOSCALE_MESO_DOMAIN") {
      for (const keyword::CardRecord& c : b.cards)
        if (c.schema().field_index("did") >= 0) domains.emplace_back(c.integer("did"), c.integer("psid"));
    }
  }
  const keyword::MeshArrays& mesh = deck.mesh();
  std::unordered_map<std::int64_t, std::size_t> node_row;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) node_row.emplace(mesh.nodes.id[i], i);
  std::vector<DomainInDeck> found;
  for (const auto& [id, set] : domains) {
    const std::vector<std::int64_t>& parts = part_sets[set];
    std::vector<std::size_t> rows;
    for (std::size_t e = 0; e < mesh.solids.size(); ++e)
      if (std::find(parts.begin(), parts.end(), mesh.solids.part[e]) != parts.end())
        for (std::size_t k = 0; k < 8; ++k)
          if (auto it = node_row.find(mesh.solids.nodes[8 * e + k]); it != node_row.end()) rows.push_back(it->second);
    if (rows.empty()) continue;
    DomainInDeck d{id, {}, 0.0};
    for (std::size_t r : rows)
      for (std::size_t c = 0; c < 3; ++c) d.centre[c] += mesh.nodes.xyz[3 * r + c] / static_cast<double>(rows.size());
    for (std::size_t r : rows)
      d.radius = std::max(d.radius, std::hypot(mesh.nodes.xyz[3 * r] - d.centre[0], mesh.nodes.xyz[3 * r + 1] - d.centre[1],
                                               mesh.nodes.xyz[3 * r + 2] - d.centre[2]));
    found.push_back(d);
  }
  return found;
}

}  // namespace jointgen
