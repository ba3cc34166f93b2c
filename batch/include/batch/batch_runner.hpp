#pragma once
// `twoscale batch` and `twoscale report`: a design study's cases run through jointgen and the
// solver as child processes, some in parallel, each in its own folder of the output folder, then
// the study's report (batch/README.md says what goes where).
//
// The executables are looked for next to the running one (build/bin holds them all). While a
// batch runs, SIGINT and SIGTERM are taken by the batch itself (blocked, then waited for): the
// running children get SIGTERM, their cases stay unfinished, and the next batch resumes them.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace batch {

constexpr int kAllFinished = 0, kSomeFailed = 1, kInputError = 2, kInterrupted = 130;

struct BatchOptions {
  std::filesystem::path cases_file;  ///< the CASES file (TOML)
  std::filesystem::path output;      ///< DIR: one folder per case, the report, cases.json
  int jobs = 1;                      ///< cases run at the same time, >= 1
  std::string resolution;            ///< replaces every case's resolution when not empty
  std::optional<double> end_time;    ///< replaces every case's termination time (ms) when set
  bool force = false;                ///< run the cases that are up to date too
  std::string program;               ///< the tool, its version and commit, for summary.md (empty: none)
};

/// Runs a study. Messages and the progress line go to `messages`; `terminal`: it is a terminal
/// (the progress line is then rewritten in place). Returns kAllFinished (every case finished or
/// was up to date), kSomeFailed, kInputError (a bad CASES file or inputs: nothing run, every
/// problem printed as file:line: field: what) or kInterrupted.
int run_batch(const BatchOptions& options, std::ostream& messages, bool terminal);

/// Writes the report of the study in `folder` again from its cases' results. Returns 0, 1 when a
/// part of it could not be written (the message says which), 2 when `folder` holds no study or
/// the plot script is not found (report_script(); nothing written).
int run_report(const std::filesystem::path& folder, std::ostream& messages, const std::string& program = {});

}  // namespace batch
