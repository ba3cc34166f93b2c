// deck: check, format, flatten, summarise and compare LS-DYNA keyword decks.
//
//   deck check FILE...            parse and validate; exit 0 clean, 2 on input errors
//   deck format IN -o OUT         canonical fixed-format rewrite of IN (its includes stay includes)
//   deck flatten IN -o OUT        one file: includes inlined, parameters substituted
//   deck stats FILE [--json]      keywords, counts, id ranges
//   deck diff A B [--rtol R]      semantic difference; exit 0 equal, 1 different, 2 input errors
// Every subcommand takes -I DIR (extra include folder) and --no-includes.

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "project_version.hpp"
#include "keyword/deck_diff.hpp"
#include "keyword/deck_files.hpp"
#include "keyword/deck_stats.hpp"
#include "keyword/reader.hpp"
#include "keyword/writer.hpp"

namespace {

constexpr int kExitInputError = 2;

// Reads a deck and prints its diagnostics to stderr; false when it had errors.
bool read_reporting(const std::string& path, const keyword::ReadOptions& options, keyword::Deck& deck,
                    bool quiet_warnings = false) {
  keyword::Diagnostics diagnostics;
  deck = keyword::read_deck(path, diagnostics, options);
  for (const auto& d : diagnostics.all())
    if (d.severity == keyword::Severity::error || !quiet_warnings) std::cerr << keyword::to_string(d) << '\n';
  if (diagnostics.n_errors() > diagnostics.all().size())
    std::cerr << path << ": ... " << diagnostics.n_errors() << " errors in all (listing stopped)\n";
  if (diagnostics.has_errors() || diagnostics.n_warnings() > 0)
    std::cerr << path << ": " << diagnostics.n_errors() << " error(s), " << diagnostics.n_warnings() << " warning(s)\n";
  return !diagnostics.has_errors();
}

int write_out(const keyword::Deck& deck, const std::string& out, const keyword::WriteOptions& options) {
  try {
    keyword::write_deck_file(deck, out, options);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

nlohmann::json range_json(const keyword::IdRange& r) {
  nlohmann::json j{{"count", r.count}};
  if (r.count) j["min"] = r.min, j["max"] = r.max;
  return j;
}

void print_stats(const std::string& path, const keyword::DeckStats& s, bool json) {
  if (json) {
    nlohmann::json j{{"file", path},
                     {"files", s.n_files},
                     {"keywords_total", s.n_blocks},
                     {"unknown_keywords", s.n_unknown},
                     {"encrypted_blocks", s.n_encrypted},
                     {"parameters", s.n_parameters},
                     {"keywords", s.keywords},
                     {"nodes", range_json(s.nodes)},
                     {"shells", range_json(s.shells)},
                     {"solids", range_json(s.solids)},
                     {"parts", range_json(s.parts)}};
    std::cout << j.dump(2) << '\n';
    return;
  }
  std::printf("%s: %zu file(s), %zu keyword blocks (%zu not interpreted), %zu encrypted, %zu parameters\n",
              path.c_str(), s.n_files, s.n_blocks, s.n_unknown, s.n_encrypted, s.n_parameters);
  auto range = [](const char* what, const keyword::IdRange& r) {
    if (r.count) std::printf("  %-8s %10zu   ids %lld..%lld\n", what, r.count, static_cast<long long>(r.min),
                             static_cast<long long>(r.max));
  };
  range("nodes", s.nodes);
  range("shells", s.shells);
  range("solids", s.solids);
  range("parts", s.parts);
  std::printf("  %-44s %8s\n", "keyword", "blocks");
  for (const auto& [name, count] : s.keywords) std::printf("  %-44s %8zu\n", name.c_str(), count);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"deck: check, format, flatten, summarise and compare LS-DYNA keyword decks"};
  app.set_version_flag("--version", std::string("deck ") + project::version() + " (commit " + project::commit() + ")");
  app.require_subcommand(1);

  std::vector<std::string> check_files;
  auto* check = app.add_subcommand("check", "parse and validate decks (exit 0 clean, 2 on input errors)");
  check->add_option("files", check_files, "keyword files")->required()->check(CLI::ExistingFile);
  bool check_quiet = false;
  check->add_flag("-q,--quiet", check_quiet, "print errors only, no warnings");

  std::string format_in, format_out;
  auto* format = app.add_subcommand("format", "rewrite a deck in canonical fixed format");
  format->add_option("input", format_in, "keyword file")->required()->check(CLI::ExistingFile);
  format->add_option("-o,--output", format_out, "output file")->required();
  bool format_preserve = false;
  format->add_flag("--preserve", format_preserve, "write unmodified keywords exactly as read");

  std::string flatten_in, flatten_out;
  auto* flatten = app.add_subcommand("flatten", "inline includes and substitute parameters");
  flatten->add_option("input", flatten_in, "keyword file")->required()->check(CLI::ExistingFile);
  flatten->add_option("-o,--output", flatten_out, "output file")->required();

  std::string stats_file;
  bool stats_json = false;
  auto* stats = app.add_subcommand("stats", "keywords, counts and id ranges of a deck");
  stats->add_option("file", stats_file, "keyword file")->required()->check(CLI::ExistingFile);
  stats->add_flag("--json", stats_json, "print JSON");

  std::string diff_a, diff_b;
  keyword::DiffOptions diff_options;
  auto* diff = app.add_subcommand("diff", "semantic difference of two decks (exit 0 equal, 1 different)");
  diff->add_option("a", diff_a, "first deck")->required()->check(CLI::ExistingFile);
  diff->add_option("b", diff_b, "second deck")->required()->check(CLI::ExistingFile);
  diff->add_option("--rtol", diff_options.rtol, "relative tolerance on numbers")->check(CLI::NonNegativeNumber);
  diff->add_option("--atol", diff_options.atol, "absolute tolerance on numbers")->check(CLI::NonNegativeNumber);

  keyword::ReadOptions read_options;
  for (auto* sub : {check, format, flatten, stats, diff}) {
    sub->add_option("-I,--include-path", read_options.include_paths, "extra folder searched for include files (one per -I)")
        ->allow_extra_args(false);
    sub->add_flag("--no-includes", [&](std::int64_t) { read_options.follow_includes = false; },
                  "do not read included files");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }

  keyword::Deck deck;
  if (*check) {
    bool ok = true;
    for (const auto& f : check_files) ok &= read_reporting(f, read_options, deck, check_quiet);
    if (ok) std::cerr << check_files.size() << " file(s) checked, no errors\n";
    return ok ? 0 : kExitInputError;
  }
  if (*format || *flatten) {
    const std::string& in = *format ? format_in : flatten_in;
    if (!read_reporting(in, read_options, deck)) return kExitInputError;  // nothing is written
    const std::string& out = *format ? format_out : flatten_out;
    if (const std::string read = keyword::deck_file_at(deck, out); !read.empty()) {
      std::cerr << "error: -o " << out << " is " << (read == deck.files().front().path ? "the input deck" : "a file the deck includes")
                << " (" << read << "): give another name (nothing written)\n";
      return kExitInputError;
    }
    keyword::WriteOptions options;
    options.flatten = static_cast<bool>(*flatten);
    if (format_preserve) options.style = keyword::WriteOptions::Style::preserve;
    return write_out(deck, out, options);
  }
  if (*stats) {
    if (!read_reporting(stats_file, read_options, deck, true)) return kExitInputError;
    print_stats(stats_file, keyword::compute_stats(deck), stats_json);
    return 0;
  }
  if (*diff) {
    keyword::Deck other;
    const bool ok_a = read_reporting(diff_a, read_options, deck, true);
    const bool ok_b = read_reporting(diff_b, read_options, other, true);
    if (!ok_a || !ok_b) return kExitInputError;
    const keyword::DiffResult result = keyword::diff_decks(deck, other, diff_options);
    for (const auto& d : result.differences) std::cout << d.where << ": " << d.what << '\n';
    if (result.n_differences > result.differences.size())
      std::cout << "... " << result.n_differences - result.differences.size() << " more\n";
    std::cout << (result.equal() ? "decks are equal" : std::to_string(result.n_differences) + " difference(s)")
              << " (A = " << diff_a << ", B = " << diff_b << ")\n";
    return result.equal() ? 0 : 1;
  }
  return 1;
}
