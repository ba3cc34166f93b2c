#include "batch/batch_runner.hpp"

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <ctime>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "batch/case_job.hpp"
#include "batch/connection_table.hpp"
#include "batch/deck_template.hpp"
#include "batch/input_hash.hpp"
#include "batch/progress_line.hpp"
#include "batch/study.hpp"
#include "batch/study_manifest.hpp"
#include "batch/study_report.hpp"
#include "installation/locate.hpp"

namespace batch {
namespace fs = std::filesystem;
namespace {

// The progress line: rewritten in place on a terminal, else a plain line whenever it changes.
class ProgressDisplay {
 public:
  ProgressDisplay(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}

  void show(const std::string& line) {
    if (terminal_) out_ << '\r' << line << "\x1b[K" << std::flush;
    else if (const std::string counts = line.substr(0, line.find(';')); counts != last_counts_) out_ << line << '\n' << std::flush;
    last_counts_ = line.substr(0, line.find(';'));
    shown_ = line;
  }
  // A message line where the progress line was (the next `show` puts that back below it).
  void message(const std::string& text) {
    if (terminal_ && !shown_.empty()) out_ << "\r\x1b[K";
    out_ << text << '\n' << std::flush;
    shown_.clear();
  }
  void finish() {
    if (terminal_ && !shown_.empty()) out_ << '\n';
    shown_.clear();
  }

 private:
  std::ostream& out_;
  bool terminal_;
  std::string shown_, last_counts_;
};

// SIGINT, SIGTERM and SIGCHLD blocked for the batch's lifetime, waited for with sigtimedwait:
// no handler, no global flag.
class BlockedSignals {
 public:
  BlockedSignals() {
    sigemptyset(&watched_);
    for (const int sig : {SIGINT, SIGTERM, SIGCHLD}) sigaddset(&watched_, sig);
    pthread_sigmask(SIG_BLOCK, &watched_, &previous_);
  }
  ~BlockedSignals() {
    const timespec none{0, 0};
    while (sigtimedwait(&watched_, nullptr, &none) > 0) {}  // what came during the shutdown is handled
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  BlockedSignals(const BlockedSignals&) = delete;
  BlockedSignals& operator=(const BlockedSignals&) = delete;

  /// Waits up to `seconds` for a child to end or an interrupt; true on SIGINT or SIGTERM.
  bool wait_interrupted(double seconds) {
    const timespec timeout{static_cast<time_t>(seconds), static_cast<long>((seconds - static_cast<time_t>(seconds)) * 1e9)};
    const int sig = sigtimedwait(&watched_, nullptr, &timeout);
    return sig == SIGINT || sig == SIGTERM;
  }
  /// Takes a pending SIGINT or SIGTERM; true when there was one.
  bool take_interrupt() {
    sigset_t pending;
    sigpending(&pending);
    if (!sigismember(&pending, SIGINT) && !sigismember(&pending, SIGTERM)) return false;
    sigset_t interrupts;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT), sigaddset(&interrupts, SIGTERM);
    const timespec none{0, 0};
    while (sigtimedwait(&interrupts, nullptr, &none) > 0) {}
    return true;
  }

 private:
  sigset_t watched_{}, previous_{};
};

// Problems that the CASES file does not show by itself: joints its connection file lacks,
// parameters its deck lacks.
void check_cases(const Study& study, const ConnectionTable& connections, const DeckTemplate& deck, std::vector<InputProblem>& problems) {
  const bool csv = is_csv_file(study.connections);
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    const CaseDefinition& c = study.cases[k];
    const std::string at = "case[" + std::to_string(k + 1) + "]";
    for (const auto& [id, entry] : c.joints) {
      const std::string field = at + ".joints." + std::to_string(id);
      if (!csv)
        problems.push_back({study.cases_file.string(), entry.line, field,
                            "joints can be given other entries in a CSV connection file only (" + study.connections.string() + " is xMCF)"});
      else if (!connections.has(id))
        problems.push_back({study.cases_file.string(), entry.line, field, "no joint " + std::to_string(id) + " in " + study.connections.string()});
    }
    deck.check(c, at, study.cases_file, problems);
  }
}

// What every case's inputs hash shares: the base deck's main file, the connection file and the
// joint database's files. Empty when one cannot be read.
std::string shared_inputs_text(const Study& study) {
  const std::optional<std::uint64_t> deck = hash_file(study.deck), connections = hash_file(study.connections);
  const std::optional<std::uint64_t> database = study.database.empty() ? std::optional<std::uint64_t>(0) : hash_folder(study.database);
  if (!deck || !connections || !database) return "";
  return "deck " + to_hex(*deck) + "\nconnections " + to_hex(*connections) + "\ndatabase " +
         (study.database.empty() ? std::string("jointgen's own") : to_hex(*database)) + "\n";
}

bool is_executable(const fs::path& p) { return ::access(p.c_str(), X_OK) == 0; }

// The cores this process may run on (its affinity mask: a container's share, not the machine's).
int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

int run_batch(const BatchOptions& options, std::ostream& messages, bool terminal) {
  std::vector<InputProblem> problems;
  Study study = read_study(options.cases_file, {options.resolution, options.end_time}, problems);
  ConnectionTable connections;
  DeckTemplate deck;
  if (problems.empty()) {
    if (is_csv_file(study.connections)) connections = ConnectionTable::read(study.connections, problems);
    deck = DeckTemplate::read(study.deck, problems);
    check_cases(study, connections, deck, problems);
  }
  const std::string shared = problems.empty() ? shared_inputs_text(study) : "";
  if (problems.empty() && shared.empty()) problems.push_back({options.cases_file.string(), 0, "", "cannot read the deck, connection file or database"});
  const fs::path bin = installation::executable_folder();  // where the project's other commands are
  CaseSetup setup{&study, &connections, &deck, bin / "jointgen", bin / "twoscale",
                  std::max(1, usable_cores() / std::max(1, options.jobs))};
  for (const fs::path& tool : {setup.jointgen, setup.twoscale})
    if (!is_executable(tool)) problems.push_back({tool.string(), 0, "", "not found (jointgen and twoscale must be in the same folder)"});
  fs::path plot_script;  // looked for now: a study's cases can take hours before the report needs it
  try {
    plot_script = report_script();
  } catch (const installation::NotFound& e) {
    problems.push_back({setup.twoscale.string(), 0, "", e.what()});
  }
  if (!problems.empty()) {
    std::stable_sort(problems.begin(), problems.end(), [](const InputProblem& a, const InputProblem& b) {
      return a.file != b.file ? a.file < b.file : a.line < b.line;
    });
    for (const InputProblem& p : problems) messages << p.to_string() << '\n';
    messages << options.cases_file.string() << ": " << problems.size() << " problem(s): nothing was run\n";
    return kInputError;
  }
  const fs::path output = fs::absolute(options.output);
  std::error_code ec;
  fs::create_directories(output, ec);
  if (const std::string problem = ec ? "cannot create " + output.string() + ": " + ec.message() : write_manifest(study, output);
      !problem.empty()) {
    messages << "error: " << problem << '\n';
    return kInputError;
  }

  std::vector<std::unique_ptr<CaseJob>> jobs;
  for (const CaseDefinition& c : study.cases)
    jobs.push_back(std::make_unique<CaseJob>(c, setup, output / c.name, to_hex(fnv1a(case_definition_text(c) + "\n" + shared))));
  ProgressDisplay progress(messages, terminal);
  ProgressCounts counts;
  std::vector<CaseJob*> queue, running, interrupted;
  for (const auto& job : jobs) {
    if (!options.force && job->up_to_date()) {
      progress.message(job->definition().name + ": up to date");
      ++counts.done;
    } else {
      queue.push_back(job.get());
    }
  }
  double finished_seconds = 0.0;
  int finished_here = 0;
  auto show = [&] {
    counts.running = static_cast<int>(running.size());
    std::vector<RunningCase> running_cases;
    for (const CaseJob* j : running) running_cases.push_back({j->seconds(), j->seconds_left()});
    progress.show(progress_text(counts, finished_here > 0 ? std::optional(finished_seconds / finished_here) : std::nullopt, running_cases,
                                options.jobs));
  };
  auto over = [&](CaseJob& job) {  // a case that has just ended, one way or the other
    if (job.state() == CaseState::finished) {
      ++counts.done, ++finished_here, finished_seconds += job.seconds();
      progress.message(job.definition().name + ": finished in " + duration_text(job.seconds()) +
                       (job.failure().empty() ? "" : " (" + job.failure() + ")"));
    } else if (job.state() == CaseState::failed) {
      ++counts.failed;
      progress.message(job.definition().name + ": failed: " + job.failure());
    } else {
      interrupted.push_back(&job);
    }
  };

  bool stop = false;
  {
    BlockedSignals signals;
    std::size_t next = 0;
    while (true) {
      stop = stop || signals.take_interrupt();
      while (!stop && running.size() < static_cast<std::size_t>(options.jobs) && next < queue.size()) {
        CaseJob& job = *queue[next++];
        job.start();
        if (job.state() == CaseState::running) running.push_back(&job);
        else over(job);
      }
      counts.to_go = static_cast<int>(queue.size() - next);
      for (auto it = running.begin(); it != running.end();) {
        CaseJob& job = **it;
        if (!job.poll()) {
          ++it;
          continue;
        }
        if (job.ended_by_interrupt_signal() && signals.take_interrupt()) stop = true, job.interrupt();
        over(job);
        it = running.erase(it);
      }
      if (stop) break;
      if (running.empty() && next == queue.size()) break;
      if (running.size() < static_cast<std::size_t>(options.jobs) && next < queue.size()) continue;  // a slot is free
      show();
      stop = signals.wait_interrupted(1.0);
    }
    if (stop) {
      for (CaseJob* job : running) job->terminate();  // all at once, then each waited for
      for (CaseJob* job : running) job->interrupt(), over(*job);
      running.clear();
    } else {
      show();
    }
    progress.finish();
  }
  if (stop) {
    std::string names;
    for (const CaseJob* job : interrupted) names += (names.empty() ? "" : ", ") + job->definition().name;
    messages << "interrupted"
             << (names.empty() ? "" : ": " + names + " left unfinished (the next batch runs " + (interrupted.size() > 1 ? "them" : "it") + " again)")
             << '\n';
    return kInterrupted;
  }
  const ReportOutcome report = write_report(study, output, plot_script, options.program);
  if (!report.table_problem.empty()) messages << "error: report: " << report.table_problem << '\n';
  if (!report.plot_problem.empty()) messages << "warning: plots not drawn: " << report.plot_problem << '\n';
  messages << study.cases.size() << " cases: " << counts.done << " finished (" << counts.done - finished_here << " up to date), "
           << counts.failed << " failed; report " << (output / "summary.md").string() << '\n';
  return counts.failed > 0 ? kSomeFailed : kAllFinished;
}

int run_report(const fs::path& folder, std::ostream& messages, const std::string& program) {
  Study study;
  if (const std::string problem = read_manifest(folder, study); !problem.empty()) {
    messages << "error: " << problem << '\n';
    return kInputError;
  }
  fs::path plot_script;
  try {
    plot_script = report_script();
  } catch (const installation::NotFound& e) {
    messages << "error: " << e.what() << '\n';
    return kInputError;
  }
  const ReportOutcome report = write_report(study, fs::absolute(folder), plot_script, program);
  if (!report.table_problem.empty()) messages << "error: " << report.table_problem << '\n';
  if (!report.plot_problem.empty()) messages << "error: plots not drawn: " << report.plot_problem << '\n';
  if (report.ok()) messages << "report " << (fs::absolute(folder) / "summary.md").string() << " and its plots written\n";
  return report.ok() ? 0 : 1;
}

}  // namespace batch
