#pragma once
// The shells of a keyword deck as jointgen needs them: nodes, elements, parts and thickness (the
// element's own from *ELEMENT_SHELL_THICKNESS, else its part's *SECTION_SHELL T1).
//
// Units: the deck's. Ownership: returns a copy of the geometry; the deck is not kept.

#include <string>
#include <vector>

#include "jointgen/flange_search.hpp"
#include "keyword/deck.hpp"

namespace jointgen {

/// Precondition: `deck` was read with its mesh arrays (any ReadOptions). Elements whose nodes,
/// part or section cannot be found are left out and named in `problems` (one line each).
ShellSurface shell_surface(const keyword::Deck& deck, std::vector<std::string>& problems);

}  // namespace jointgen
