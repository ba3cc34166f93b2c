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
  if (domains.empty()) return {};  // a user's shell deck: no node index to build
  // One pass over the solids, each to the domain its part is in (the first that lists it).
  std::unordered_map<std::int64_t, std::size_t> domain_of_part;
  for (std::size_t d = 0; d < domains.size(); ++d)
    for (std::int64_t part : part_sets[domains[d].second]) domain_of_part.emplace(part, d);
  const keyword::MeshArrays& mesh = deck.mesh();
  std::unordered_map<std::int64_t, std::size_t> node_row;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) node_row.emplace(mesh.nodes.id[i], i);
  std::vector<std::vector<std::size_t>> rows(domains.size());
  for (std::size_t e = 0; e < mesh.solids.size(); ++e)
    if (const auto domain = domain_of_part.find(mesh.solids.part[e]); domain != domain_of_part.end())
      for (std::size_t k = 0; k < 8; ++k)
        if (const auto it = node_row.find(mesh.solids.nodes[8 * e + k]); it != node_row.end()) rows[domain->second].push_back(it->second);
  std::vector<DomainInDeck> found;
  for (std::size_t d = 0; d < domains.size(); ++d) {
    if (rows[d].empty()) continue;
    DomainInDeck room{domains[d].first, {}, 0.0};
    for (std::size_t r : rows[d])
      for (std::size_t c = 0; c < 3; ++c) room.centre[c] += mesh.nodes.xyz[3 * r + c] / static_cast<double>(rows[d].size());
    for (std::size_t r : rows[d])
      room.radius = std::max(room.radius, std::hypot(mesh.nodes.xyz[3 * r] - room.centre[0], mesh.nodes.xyz[3 * r + 1] - room.centre[1],
                                                     mesh.nodes.xyz[3 * r + 2] - room.centre[2]));
    found.push_back(room);
  }
  return found;
}

}  // namespace jointgen
