#pragma once
// The meso domains a deck already has (*TWOSCALE_MESO_DOMAIN: a master deck jointgen wrote, or a
// user's own), each as the sphere round its solids' nodes: the room it takes. jointgen refuses a
// new joint that overlaps one (a second bolt at a site that has one would be a second, coincident
// meso model in the solver), and `jointgen check` names two that overlap.
//
// Units: the deck's. Ownership: returns values.

#include <cstdint>
#include <vector>

#include "jointgen/flange_search.hpp"
#include "keyword/deck.hpp"

namespace jointgen {

struct DomainInDeck {
  std::int64_t id = 0;  ///< its DID
  Point centre{};       ///< the mean of its solids' nodes
  double radius = 0.0;  ///< the farthest of them from the centre
};

/// Every *TWOSCALE_MESO_DOMAIN of `deck` whose part set holds solids, in the deck's order.
std::vector<DomainInDeck> domains_in_deck(const keyword::Deck& deck);

}  // namespace jointgen
