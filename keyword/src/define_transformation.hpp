#pragma once
// The geometric map of a *DEFINE_TRANSFORMATION: its steps (TRANSL, SCALE, ROTATE, with POINTs
// for ROTATE's two-point form) composed, in the order they are listed, into one affine map
// x -> A x + b. *INCLUDE_TRANSFORM applies it to the node coordinates of the file it includes.
// Private to the keyword library.

#include <array>
#include <optional>
#include <string>

#include "keyword/deck.hpp"
#include "keyword/diagnostics.hpp"

namespace keyword::detail {

/// x -> A x + b on points in the deck's length unit; A row-major.
struct AffineMap {
  std::array<double, 9> a{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> b{0, 0, 0};

  /// Maps the point xyz[0..2] in place.
  void apply(double* xyz) const;
  /// This map first, then `next`.
  [[nodiscard]] AffineMap then(const AffineMap& next) const;
  [[nodiscard]] bool is_identity() const;
};

/// The map `block` (a *DEFINE_TRANSFORMATION, read without errors) defines. An option this
/// library does not support (MIRROR, POS6N, POS6P, TRANSL2ND, ...) or a degenerate step (a zero
/// axis, a zero scale factor, an unknown POINT) is an error at its card in `file`, naming the
/// option and `used_by` (where the transformation is used); the result is then empty.
std::optional<AffineMap> transformation_map(const KeywordBlock& block, const std::string& file,
                                            const std::string& used_by, Diagnostics& diagnostics);

}  // namespace keyword::detail
