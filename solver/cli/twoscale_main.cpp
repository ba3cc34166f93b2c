// twoscale: the explicit two-scale solver.
//
//   twoscale run DECK -o DIR [--threads N] [--end-time T] [--tssfac F] [--quiet] [--overwrite]
//   mpirun -np N twoscale run DECK -o DIR ...   (rank 0: the macro domain; meso domains spread over the ranks)
//   twoscale batch CASES -o DIR [--jobs N] [--resolution coarse|medium|fine] [--end-time T] [--force]
//   twoscale report DIR
//
// Exit codes of run: 0 normal termination, 2 input error, 3 numerical failure, 130 / 143 stopped by
// SIGINT / SIGTERM (the results up to there written), 1 anything else.
// batch: 0 every case finished, 1 some failed, 2 input error (nothing run), 130 interrupted;
// report: 0 written, 1 some part not written, 2 DIR holds no study or report.py is not found (batch/README.md).

#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <omp.h>

#include "project_version.hpp"
#include "batch/batch_runner.hpp"

#include "keyword/deck_files.hpp"
#include "keyword/reader.hpp"
#include "process/interrupt_watch.hpp"
#include "process/parent_watch.hpp"
#include "solver/model_builder.hpp"
#include "solver/results_folder.hpp"
#include "solver/simulation.hpp"

namespace {
constexpr int kInputError = 2, kNumericalFailure = 3;

// A finite number within [low, high] (CLI11's ranges let "nan" through and print the largest
// double as an open end); `what` says what it must be when it is not.
CLI::Validator within(double low, double high, std::string what = {}) {
  if (what.empty()) {
    std::ostringstream range;
    range << "a number from " << low << " to " << high;
    what = range.str();
  }
  return CLI::Validator(
      [low, high, what](std::string& text) -> std::string {
        double value = 0.0;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) return "'" + text + "' is not a number";
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        return std::isfinite(value) && value >= low && value <= high ? std::string() : "must be " + what + ", not " + text;
      },
      "", "within");
}

// Prints every diagnostic (on one rank only); keeps the warnings for messages.log. False when
// there were errors.
bool report(const keyword::Diagnostics& diagnostics, std::vector<std::string>& warnings, bool print) {
  for (const auto& d : diagnostics.all()) {
    if (print) std::cerr << keyword::to_string(d) << '\n';
    if (d.severity == keyword::Severity::warning) warnings.push_back(keyword::to_string(d));
  }
  return !diagnostics.has_errors();
}
// The deck's file (the deck or an include) that a run into `folder` would write over or remove,
// if any: one in the folder itself with the name of a file the run writes.
std::string input_among_results(const keyword::Deck& deck, const std::string& folder) {
  for (const std::string& file : keyword::deck_files_under(deck, folder)) {
    const std::filesystem::path path(file);
    std::error_code ec;
    const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (solver::is_run_output(path.filename().string()) && std::filesystem::equivalent(parent, folder, ec)) return file;
  }
  return {};
}
}  // namespace

int main(int argc, char** argv) {
  // Before MPI and OpenMP start threads: every thread inherits the blocked interrupts.
  process::InterruptWatch interrupts;
  const solver::MesoExchange exchange(&argc, &argv);  // MPI, when mpirun started this process
  const bool speaks = exchange.rank() == 0;
  CLI::App app{"twoscale: explicit two-scale crash solver for jointed shell structures"};
  const std::string program = std::string("twoscale ") + project::version() + " (commit " + project::commit() + ")";
  app.set_version_flag("--version", program);
  app.require_subcommand(1);
  std::string deck_path, output;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a keyword deck");
  run->add_option("deck", deck_path, "keyword deck")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", output, "results folder (created if missing)")->required();
  run->add_flag("-q,--quiet", quiet, "no progress line");
  bool overwrite = false;
  run->add_flag("--overwrite", overwrite, "replace results in the folder that no manifest of an earlier run lists");
  int threads = 0;
  run->add_option("-t,--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")->check(within(1, 1024));
  double end_time = 0.0;
  run->add_option("--end-time", end_time, "stop at this time instead of *CONTROL_TERMINATION ENDTIM (a quick look at a deck)")
      ->check(within(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), "a positive time (ms)"));
  double tssfac = 0.0;
  run->add_option("--tssfac", tssfac, "time step scale factor instead of *CONTROL_TIMESTEP TSSFAC (and of the meso domains' TSSFM unless "
                                      "*CONTROL_TWOSCALE sets one)")
      ->check(within(1e-3, 1.0));
  batch::BatchOptions batch_options;
  auto* batch_command = app.add_subcommand("batch", "run a design study's cases through jointgen and the solver, then report");
  batch_command->add_option("cases", batch_options.cases_file, "CASES file (TOML, batch/README.md)")->required()->check(CLI::ExistingFile);
  batch_command->add_option("-o,--output", batch_options.output, "output folder: one folder per case, the report")->required();
  batch_command->add_option("-j,--jobs", batch_options.jobs, "cases run at the same time (default 1)")->check(within(1, 1024));
  batch_command->add_option("--resolution", batch_options.resolution, "every case's jointgen resolution, whatever the CASES file says")
      ->check(CLI::IsMember({"coarse", "medium", "fine"}));
  batch_command->add_option("--end-time", batch_options.end_time, "every case's termination time (ms), whatever the CASES file says")
      ->check(within(std::numeric_limits<double>::min(), std::numeric_limits<double>::max(), "a positive time (ms)"));
  batch_command->add_flag("--force", batch_options.force, "run the cases that are up to date too");
  std::string report_folder;
  auto* report_command = app.add_subcommand("report", "write a batch's report again from its cases' results");
  report_command->add_option("folder", report_folder, "the batch's output folder")->required()->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputError;
  }
  batch_options.program = program;
  if (!run->parsed()) interrupts.release();  // batch takes them its own way; report does not poll
  if (batch_command->parsed()) return batch::run_batch(batch_options, std::cerr, isatty(STDERR_FILENO) != 0);
  if (report_command->parsed()) return batch::run_report(report_folder, std::cerr, program);

  process::stop_with_parent();  // under a batch: a batch killed takes its runs with it
  if (threads > 0) omp_set_num_threads(threads);
  keyword::Diagnostics diagnostics;
  keyword::ReadOptions read_options;
  read_options.keep_mesh_text = false;  // the model needs the arrays, not the text
  const keyword::Deck deck = keyword::read_deck(deck_path, diagnostics, read_options);
  std::vector<std::string> warnings;
  if (!report(diagnostics, warnings, speaks)) return kInputError;
  keyword::Diagnostics model_diagnostics;
  solver::Model model = solver::build_model(deck, model_diagnostics);
  if (!report(model_diagnostics, warnings, speaks)) {
    if (speaks) std::cerr << deck_path << ": " << model_diagnostics.n_errors() << " error(s): nothing was run\n";
    return kInputError;
  }
  if (end_time > 0.0) {
    std::ostringstream note;
    note << "--end-time " << end_time << " replaces *CONTROL_TERMINATION ENDTIM " << model.end_time;
    warnings.push_back(note.str());
    model.end_time = end_time;
  }
  if (tssfac > 0.0) {
    std::ostringstream note;
    note << "--tssfac " << tssfac << " replaces *CONTROL_TIMESTEP TSSFAC " << model.time_step_scale;
    warnings.push_back(note.str());
    model.time_step_scale = tssfac;
  }
  // The folder made ready by rank 0 alone, before any rank writes into it; every rank learns
  // whether it could be.
  bool ready = true;
  if (speaks) {
    if (const std::string file = input_among_results(deck, output); !file.empty()) {
      std::cerr << "error: " << file << " is read by the deck and is a file the run writes in " << output
                << ": give another results folder (nothing was run)\n";
      ready = false;
    }
    if (ready) {
      const solver::FolderPreparation prepared = solver::prepare_results_folder(output, overwrite);
      if (!prepared.ok) std::cerr << "error: " << prepared.error << " (nothing was run)\n";
      else if (!prepared.removed.empty())
        warnings.push_back("the earlier run's " + std::to_string(prepared.removed.size()) + " files in " + output +
                           " were removed (its " + solver::kManifestName + ")");
      ready = prepared.ok;
    }
  }
  if (!exchange.broadcast(ready)) return kInputError;
  solver::RunOptions options{output, quiet || !speaks, std::move(warnings), &exchange, program, speaks ? &interrupts : nullptr};
  const solver::RunResult result = solver::run_simulation(model, options, std::cerr);
  if (!speaks) return result.status == solver::RunStatus::normal ? 0 : kNumericalFailure;
  switch (result.status) {
    case solver::RunStatus::normal:
      if (!quiet) std::cerr << "normal termination: " << result.cycles << " cycles, t = " << result.end_time << '\n';
      return 0;
    case solver::RunStatus::numerical_failure:
      std::cerr << "numerical failure: " << result.message << '\n';
      return kNumericalFailure;
    case solver::RunStatus::output_failure:
      std::cerr << "error: " << result.message << '\n';
      return 1;
    case solver::RunStatus::interrupted:
      std::cerr << "interrupted: " << result.message << '\n';
      return 128 + result.signal;
    case solver::RunStatus::input_error:
      std::cerr << "error: " << result.message << " (nothing was run)\n";
      return kInputError;
  }
  return 1;
}
