#pragma once
// What realising one joint gives: its keyword text and a count of what it holds, and the free id
// ranges every joint takes its ids from.
//
// Ids: each joint takes contiguous blocks of node, element, part, section, material and set ids
// from the first free ones above the deck's largest, in the order the joints are realised, so the
// same input gives the same ids. Ownership: plain values.

#include <cstdint>
#include <string>

namespace jointgen {

/// The first free ids of the deck the joint goes into (each joint takes what it needs from here).
struct FreeIds {
  std::int64_t node = 1, element = 1, part = 1, section = 1, material = 1, set = 1, domain = 1;
};

struct JointKeywords {
  std::string keywords;  ///< the joint's keywords, ready to follow the deck
  std::size_t nodes = 0, hexahedra = 0, coupling_points = 0;
  FreeIds first;         ///< the ids it starts from (its ranges end where the next joint's start)
};

}  // namespace jointgen
