#pragma once
// The base deck's main file as a template for each case's copy: where its *PARAMETER values are
// (so that a case can set them) and which of its *INCLUDE / *INCLUDE_PATH names are relative to
// its folder (so that the copy, written in another folder, still finds the same files).
//
// The keyword library locates the blocks and their lines (includes are not followed: only the
// main file is copied); the copy is then the main file's text line by line with those lines
// edited, every other byte unchanged. Ownership: plain values; no file is held open.

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "batch/study.hpp"

namespace batch {

class DeckTemplate {
 public:
  /// Reads `main_file` (a problem goes to `problems` when it cannot be read).
  static DeckTemplate read(const std::filesystem::path& main_file, std::vector<InputProblem>& problems);

  /// Checks `c`'s parameters against the deck: each must be defined by a *PARAMETER(_LOCAL) or
  /// *PARAMETER_EXPRESSION(_LOCAL) card of the main file, with a value of its type (R: a number,
  /// I: an integer, C: text) that fits its field. Problems name the CASES file's line
  /// (`cases_file`) and the case's key path `at` ("case[2]").
  void check(const CaseDefinition& c, const std::string& at, const std::filesystem::path& cases_file,
             std::vector<InputProblem>& problems) const;

  /// Writes the copy with `parameters` set to `out` (through a temporary name). Precondition:
  /// `check` found no problem with them. Returns an empty string, or what went wrong.
  [[nodiscard]] std::string write(const std::map<std::string, ParameterValue>& parameters, const std::filesystem::path& out) const;

 private:
  struct ParameterSite {
    std::string name;           // as the deck spells it
    char type = 'R';            // R, I or C
    int line = 0;               // 1-based, in the main file
    std::size_t column = 0;     // 0-based start of the value's text
    std::size_t width = 0;      // the value field's width; 0: free format or an expression (no limit)
    bool to_end = false;        // an expression: the value is the rest of the card
  };

  [[nodiscard]] std::vector<const ParameterSite*> sites_of(const std::string& name) const;
  // The value's text for `site`, or nullopt with `why` set.
  static std::optional<std::string> value_text(const ParameterSite& site, const ParameterValue& value, std::string& why);

  std::filesystem::path main_file_;
  std::vector<ParameterSite> sites_;
  std::map<int, std::optional<std::string>> include_lines_;  // line -> its absolute name, or nullopt: dropped (a continuation)
};

}  // namespace batch
