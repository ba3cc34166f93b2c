#pragma once
// The run: a model, its domain, the time loop and the results folder. Writes glstat.csv,
// nodout.csv, bndout.csv (when the deck asks for them) and messages.log, each flushed as the run
// goes, so that a run stopped at any moment leaves readable results up to its last output.

#include <iosfwd>
#include <string>
#include <vector>

#include "process/interrupt_watch.hpp"
#include "solver/meso_exchange.hpp"
#include "solver/model.hpp"

namespace solver {

struct RunOptions {
  std::string output_folder;
  bool quiet = false;  ///< no progress line
  std::vector<std::string> warnings;  ///< from reading and building the model, repeated in messages.log
  const MesoExchange* exchange = nullptr;  ///< MPI ranks (borrowed); null or inactive: one process
  std::string program;  ///< the tool, its version and commit: messages.log's first line (empty: none)
  const process::InterruptWatch* interrupts = nullptr;  ///< SIGINT / SIGTERM taken each cycle (borrowed); null: none
};

enum class RunStatus { normal, numerical_failure, output_failure, input_error, interrupted };

struct RunResult {
  RunStatus status = RunStatus::normal;
  std::string message;  ///< what went wrong, when something did
  std::int64_t cycles = 0;
  double end_time = 0.0;
  double seconds = 0.0;  ///< wall time of the time loop
  int signal = 0;        ///< interrupted: the signal that stopped the run
};

/// Runs `model` to its termination time or cycle. Precondition: the model was built without
/// errors and `options.output_folder` exists and is writable. Under MPI every rank calls it with
/// the same model: rank 0 runs the loop and writes the histories, the others advance their meso
/// domains and write their field output (their result says only where they stopped).
RunResult run_simulation(const Model& model, const RunOptions& options, std::ostream& progress);

}  // namespace solver
