#pragma once
// One case of a batch, from its inputs to its results, in DIR/<name>/:
//   1. the case's connection file (the base one with its joints' entries replaced) and deck (the
//      base deck's main file with its parameters set, includes pointing at the originals);
//   2. `jointgen import deck.k connections.csv --resolution R [--folder DB] -o joined.k`
//      (output in jointgen.log);
//   3. `twoscale run joined.k -o results [--end-time T] --quiet` (output in run.log);
// then outcome.json (status, stage, exit, wall time, why) and, only when it finished,
// inputs.hash: what makes the next batch skip it.
//
// A job never blocks: `start` launches step 2 and `poll` moves on when a child has ended.
// Ownership: a job owns its children (destroying a running job stops them); it only refers to
// the CaseDefinition and CaseSetup it was made with, which must outlive it.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "batch/child_process.hpp"
#include "batch/connection_table.hpp"
#include "batch/deck_template.hpp"
#include "batch/study.hpp"

namespace batch {

/// What every case of a study shares.
struct CaseSetup {
  const Study* study = nullptr;
  const ConnectionTable* connections = nullptr;  ///< the base CSV (unused for an xMCF file)
  const DeckTemplate* deck = nullptr;
  std::filesystem::path jointgen, twoscale;      ///< the executables
  int threads = 1;                               ///< OMP_NUM_THREADS of each child
};

enum class CaseState { waiting, running, finished, failed, interrupted };

class CaseJob {
 public:
  /// `folder`: DIR/<name>; `inputs_hash`: what inputs.hash gets when the case finishes.
  CaseJob(const CaseDefinition& definition, const CaseSetup& setup, std::filesystem::path folder, std::string inputs_hash);

  /// Whether the case finished before with these very inputs (inputs.hash and a normal
  /// termination in results/messages.log).
  [[nodiscard]] bool up_to_date() const;

  /// Clears what an earlier run left, writes the case's inputs and starts jointgen. A case whose
  /// inputs cannot be written (or whose tool cannot start) has failed when this returns.
  void start();
  /// Advances when a child has ended; true once the case is over (finished or failed).
  bool poll();
  /// Sends SIGTERM to the running child, if any (returns at once: `interrupt` waits).
  void terminate();
  /// Stops the running child (SIGTERM, SIGKILL after 10 s), waits for it and marks the case
  /// interrupted; so too a case that has just failed because SIGINT or SIGTERM ended its child
  /// (a terminal's Ctrl-C reaches the children as well as the batch).
  void interrupt();
  /// Whether the case failed because SIGINT or SIGTERM ended its child (killed by it, or exited
  /// with 128 + it after stopping cleanly).
  [[nodiscard]] bool ended_by_interrupt_signal() const;

  [[nodiscard]] CaseState state() const { return state_; }
  [[nodiscard]] const CaseDefinition& definition() const { return definition_; }
  /// Seconds since `start` (the whole case once it is over).
  [[nodiscard]] double seconds() const;
  /// While the solver runs a case with an end time: the seconds it still needs, from the time its
  /// glstat.csv has reached and the wall time of the run so far; nullopt before 1 % is done.
  [[nodiscard]] std::optional<double> seconds_left() const;
  /// One paragraph: how it failed (stage, exit, jointgen's reasons) and the last lines of its log.
  [[nodiscard]] const std::string& failure() const { return failure_; }

 private:
  void start_run();
  void fail(const std::string& stage, const std::optional<ExitStatus>& status, const std::string& why);
  void write_outcome(const std::string& stage, const std::optional<ExitStatus>& status) const;
  [[nodiscard]] std::filesystem::path connection_file() const;

  const CaseDefinition& definition_;
  const CaseSetup& setup_;
  std::filesystem::path folder_;
  std::string inputs_hash_;
  CaseState state_ = CaseState::waiting;
  std::string stage_;  // "jointgen" or "run" while running
  std::optional<ChildProcess> child_;
  std::optional<ExitStatus> last_status_;  // of the child that ended last
  std::chrono::steady_clock::time_point started_{}, run_started_{}, ended_{};
  std::string failure_, reason_;
};

}  // namespace batch
