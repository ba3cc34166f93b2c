#pragma once
// *INCLUDE_TRANSFORM applied. The reader reads a transformed include like any other and notes,
// in SourceFile::include_transform, which *INCLUDE_TRANSFORM brought the file in; once the whole
// deck is read (a *DEFINE_TRANSFORMATION may come after its use) this pass gives the blocks of
// those files, and of the files they include in turn, the id offsets, unit factors, title prefix
// and suffix and *DEFINE_TRANSFORMATION of their include chain, innermost first.
// Private to the keyword library.

#include "keyword/deck.hpp"
#include "keyword/diagnostics.hpp"

namespace keyword::detail {

/// Applies every *INCLUDE_TRANSFORM of `deck` to the blocks (cards and mesh arrays) of the files
/// it read, in place, and marks the blocks it changed `transformed`. With `includes_followed`,
/// an *INCLUDE_TRANSFORM whose file could not be read is checked too (its TRANID, factors), so
/// that one run reports all its problems.
/// Errors: a TRANID without its *DEFINE_TRANSFORMATION, an unsupported transformation option, a
/// negative offset or factor, offsets that make node, element or part ids collide.
/// Warnings: a keyword whose ids, dimensions or geometry the schema does not describe, when the
/// transform would have to change them; options it does not apply (FCTTEM, FCTCHG, INCOUT1).
void apply_include_transforms(Deck& deck, Diagnostics& diagnostics, bool includes_followed);

}  // namespace keyword::detail
