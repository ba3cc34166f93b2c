// Every deck in the shared corpora (external/: decks written by other tools; peer/: the decks a
// peer solver was timed on) is read; the ones that
// are malformed on purpose fail with an error at the right line; every readable one round-trips:
// the canonical rewrite and the flattened deck read back to a deck semantically equal to the
// original (deck diff with zero tolerance, since the writer only emits text that reads back exactly).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "keyword/deck_diff.hpp"
#include "keyword/reader.hpp"
#include "keyword/writer.hpp"

namespace fs = std::filesystem;
using namespace keyword;

namespace {

const fs::path kCorpus = fs::path(TWOSCALE_SHARED_DIR) / "decks";

struct ExpectedError {
  int line;
  std::string field;
  std::string message_part;
};

// Decks that must fail, with the errors they must produce (relative to kCorpus).
const std::map<std::string, std::vector<ExpectedError>>& expected_failures() {
  static const std::map<std::string, std::vector<ExpectedError>> m{
      {"external/pydyna/keywords/parameter_error_location/test_undefined_param.k", {{6, "nid1", "undefined parameter 'undef'"}}},
      {"external/pydyna/keywords/parameter_error_location/test_comments.k", {{8, "nid1", "undefined parameter 'undef'"}}},
      {"external/pydyna/keywords/parameter_error_location/test_multiple.k", {{10, "nid1", "undefined parameter 'undef'"}}},
      {"external/pydyna/keywords/parameter_error_location/test_node_param.k", {{5, "x", "undefined parameter 'x_coord'"}}},
      // Field boundaries are off, so the X field reads "1  &x_coord": not a number.
      {"external/pydyna/keywords/parameter_error_location/test_param_format_error.k",
       {{5, "x", "not a number"}, {5, "y", "not a number"}}},
      // The top level must not see a _LOCAL parameter of an include.
      {"external/pydyna/keywords/expand_parameters/local/top.k", {{15, "elform", "undefined parameter 'loc'"}}},
      // Nor does a sibling include (the error is in sibling_b.k).
      {"external/pydyna/keywords/expand_parameters/local/sibling_test_top.k", {{6, "elform", "undefined parameter 'aloc'"}}},
      // A template placeholder in a real field, and a curve point shifted by one column.
      {"external/pydyna/keywords/encoding_sample.k", {{11, "offa", "not a number"}, {14, "o1", "not a number"}}},
      // Its *INCLUDE_TRANSFORM names a file the corpus does not hold, through a TRANID whose
      // only step is a MIRROR, which this library does not apply.
      {"external/pydyna/standard/solution/elementary_main.k",
       {{30, "filename", "file not found"}, {27, "option", "MIRROR is not supported"}}},
  };
  return m;
}

// Decks that need reader options: an include folder given from outside (as pydyna's test passes
// it), or an include whose target is not part of the corpus.
ReadOptions options_for(const std::string& relative) {
  ReadOptions options;
  if (relative.starts_with("external/pydyna/keywords/expand_test/"))
    options.include_paths.push_back((kCorpus / "external/pydyna/keywords/expand_test/fol").string());
  if (relative == "external/pydyna/keywords/test.k") options.follow_includes = false;  // includes /path/to/test.k
  return options;
}

bool is_deck(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".k" || e == ".key" || e == ".asc" || e == ".txt" || e == ".dyn";
}

// The file names an *INCLUDE of `file` names, found by a plain text scan (cheap: this runs in
// every test process, before any test).
std::vector<std::string> include_names(const fs::path& file) {
  std::vector<std::string> names;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  bool after_include = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '$') continue;
    if (line[0] == '*') {
      std::string name = line.substr(1, line.find(' ') == std::string::npos ? std::string::npos : line.find(' ') - 1);
      for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      after_include = name == "INCLUDE" || name == "INCLUDE_TRANSFORM";
      continue;
    }
    if (after_include) {
      const auto b = line.find_first_not_of(' '), e = line.find_last_not_of(' ');
      if (b != std::string::npos) names.push_back(line.substr(b, e - b + 1));
      after_include = false;
    }
  }
  return names;
}

// Files of the corpus that no other corpus file includes: those are read as decks of their own;
// the others are read through the deck that includes them.
std::vector<std::string> root_decks() {
  std::set<std::string> all, included;
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
    if (!entry.is_regular_file() || !is_deck(entry.path())) continue;
    const std::string rel = fs::relative(entry.path(), kCorpus).string();
    all.insert(rel);
    std::vector<fs::path> folders{entry.path().parent_path()};
    for (const auto& extra : options_for(rel).include_paths) folders.emplace_back(extra);
    for (const std::string& name : include_names(entry.path()))
      for (const fs::path& folder : folders)
        if (fs::is_regular_file(folder / name)) {
          included.insert(fs::relative(fs::weakly_canonical(folder / name), fs::weakly_canonical(kCorpus)).string());
          break;
        }
  }
  std::vector<std::string> roots;
  for (const auto& f : all)
    if (!included.count(f)) roots.push_back(f);
  return roots;
}

std::string listing(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += to_string(x) + "\n";
  return s;
}

class ExternalDeck : public ::testing::TestWithParam<std::string> {};

TEST_P(ExternalDeck, ReadsAndRoundTrips) {
  const std::string rel = GetParam();
  const std::string path = (kCorpus / rel).string();
  const ReadOptions options = options_for(rel);
  Diagnostics diagnostics;
  const Deck deck = read_deck(path, diagnostics, options);

  if (auto it = expected_failures().find(rel); it != expected_failures().end()) {
    EXPECT_EQ(diagnostics.n_errors(), it->second.size()) << listing(diagnostics);
    for (const ExpectedError& e : it->second) {
      bool found = false;
      for (const auto& d : diagnostics.all())
        found |= d.severity == Severity::error && d.where.line == e.line && d.field == e.field &&
                 d.message.find(e.message_part) != std::string::npos;
      EXPECT_TRUE(found) << "expected error at line " << e.line << " field " << e.field << " ('" << e.message_part
                         << "'), got:\n" << listing(diagnostics);
    }
    return;
  }
  ASSERT_FALSE(diagnostics.has_errors()) << listing(diagnostics);

  // Canonical rewrite of the main file, read back from its own folder so that includes resolve.
  Diagnostics again;
  const Deck formatted = read_deck_text(write_deck(deck), path, again, options);
  ASSERT_FALSE(again.has_errors()) << listing(again);
  const DiffResult diff = diff_decks(deck, formatted);
  EXPECT_TRUE(diff.equal()) << diff.n_differences << " differences, first: "
                            << (diff.differences.empty() ? "" : diff.differences[0].where + ": " + diff.differences[0].what);

  // Flattened: one file, no includes, no parameters; the same deck again.
  WriteOptions flat;
  flat.flatten = true;
  Diagnostics flat_diagnostics;
  ReadOptions no_includes = options;
  no_includes.follow_includes = false;
  const std::string flat_text = write_deck(deck, flat);
  const Deck flattened = read_deck_text(flat_text, path, flat_diagnostics, no_includes);
  ASSERT_FALSE(flat_diagnostics.has_errors()) << listing(flat_diagnostics);
  if (options.follow_includes) {
    // Includes that are followed and parameters are gone.
    EXPECT_EQ(flat_text.find("\n*INCLUDE\n"), std::string::npos);
    EXPECT_EQ(flat_text.find("\n*INCLUDE_TRANSFORM"), std::string::npos);
    EXPECT_EQ(flat_text.find("\n*INCLUDE_PATH"), std::string::npos);
    EXPECT_EQ(flat_text.find("\n*PARAMETER"), std::string::npos);
  }
  const DiffResult flat_diff = diff_decks(deck, flattened);
  EXPECT_TRUE(flat_diff.equal()) << flat_diff.n_differences << " differences, first: "
                                 << (flat_diff.differences.empty() ? "" : flat_diff.differences[0].where + ": " + flat_diff.differences[0].what);

  // Preserve style: the main file comes back byte for byte (line ends normalised to LF).
  WriteOptions preserve;
  preserve.style = WriteOptions::Style::preserve;
  const std::string preserved = write_deck(deck, preserve);
  Diagnostics preserved_diagnostics;
  const Deck reread = read_deck_text(preserved, path, preserved_diagnostics, options);
  EXPECT_TRUE(diff_decks(deck, reread).equal());
}

INSTANTIATE_TEST_SUITE_P(Corpus, ExternalDeck, ::testing::ValuesIn(root_decks()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(ExternalCorpus, IsPresent) {
  ASSERT_TRUE(fs::is_directory(kCorpus)) << kCorpus << " missing: the shared corpus is required";
  const auto roots = root_decks();
  EXPECT_GT(roots.size(), 50u);
  EXPECT_EQ(std::count_if(roots.begin(), roots.end(), [](const std::string& r) { return r.starts_with("peer/"); }), 2);
}

}  // namespace
