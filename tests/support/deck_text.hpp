#pragma once
// Writing keyword decks in tests: fixed-width fields and a model built from deck text with every
// diagnostic of the reader and the model builder reported as a test failure.

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "keyword/reader.hpp"
#include "solver/model_builder.hpp"

namespace test_support {

/// A real in `width` columns (general format, as many digits as fit).
inline std::string field(double v, int width = 10) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%*.*g", width, width - 4, v);
  return buffer;
}
/// A small real in ten columns, exponent form.
inline std::string efield(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%10.3e", v);
  return buffer;
}
/// An integer in `width` columns.
inline std::string ifield(long long v, int width = 10) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%*lld", width, v);
  return buffer;
}

/// The model of a deck given as text; errors fail the calling test with their messages.
inline solver::Model build(const std::string& text) {
  keyword::Diagnostics d;
  const keyword::Deck deck = keyword::read_deck_text(text, "/tmp/verification.k", d);
  std::string messages;
  for (const auto& x : d.all()) messages += keyword::to_string(x) + "\n";
  EXPECT_FALSE(d.has_errors()) << messages;
  keyword::Diagnostics md;
  solver::Model model = solver::build_model(deck, md);
  for (const auto& x : md.all()) messages += keyword::to_string(x) + "\n";
  EXPECT_FALSE(md.has_errors()) << messages;
  return model;
}

/// The errors building the model of a deck given as text reports (the deck itself must read
/// without error, else the calling test fails).
inline std::vector<keyword::Diagnostic> build_errors(const std::string& text) {
  keyword::Diagnostics d;
  const keyword::Deck deck = keyword::read_deck_text(text, "/tmp/verification.k", d);
  EXPECT_FALSE(d.has_errors());
  keyword::Diagnostics md;
  (void)solver::build_model(deck, md);
  std::vector<keyword::Diagnostic> errors;
  for (const auto& x : md.all())
    if (x.severity == keyword::Severity::error) errors.push_back(x);
  return errors;
}

}  // namespace test_support
