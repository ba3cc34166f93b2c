#include "batch/case_job.hpp"

#include <csignal>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "batch/csv_table.hpp"

namespace batch {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kLogLines = 5;  // of a failed child's log, in the batch's messages

bool has_line(const fs::path& file, const std::string& wanted) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (line == wanted) return true;
  return false;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  return out ? "" : "cannot write " + file.string();
}

// Why jointgen did not realise every connection: its report's rows that are not "realized".
std::string jointgen_reasons(const fs::path& report) {
  const std::optional<CsvTable> table = CsvTable::read(report);
  if (!table) return "";
  const int id = table->column("id"), type = table->column("type"), size = table->column("size");
  const int status = table->column("status"), detail = table->column("detail");
  auto field = [](const std::vector<std::string>& row, int k) { return k >= 0 && static_cast<std::size_t>(k) < row.size() ? row[static_cast<std::size_t>(k)] : ""; };
  std::string reasons;
  for (const auto& row : table->rows()) {
    if (field(row, status) == "realized") continue;
    reasons += (reasons.empty() ? "" : "; ") + std::string("joint ") + field(row, id) + " (" + field(row, type) + " " + field(row, size) +
               "): " + field(row, status) + ": " + field(row, detail);
  }
  return reasons;
}

}  // namespace

CaseJob::CaseJob(const CaseDefinition& definition, const CaseSetup& setup, fs::path folder, std::string inputs_hash)
    : definition_(definition), setup_(setup), folder_(std::move(folder)), inputs_hash_(std::move(inputs_hash)) {}

bool CaseJob::up_to_date() const {
  std::string stored = read_text(folder_ / "inputs.hash");
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r')) stored.pop_back();
  return stored == inputs_hash_ && has_line(folder_ / "results" / "messages.log", "normal termination");
}

fs::path CaseJob::connection_file() const {
  const std::string extension = setup_.study->connections.extension().string();
  return folder_ / ("connections" + extension);
}

double CaseJob::seconds() const {
  if (state_ == CaseState::waiting) return 0.0;
  const auto end = state_ == CaseState::running ? std::chrono::steady_clock::now() : ended_;
  return std::chrono::duration<double>(end - started_).count();
}

namespace {

// The simulated time of a results folder's last glstat.csv row (its first field), if any.
std::optional<double> last_glstat_time(const fs::path& glstat) {
  std::ifstream in(glstat, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);  // one row is a few hundred bytes
  in.seekg(size - tail);
  std::string text(static_cast<std::size_t>(tail), '\0');
  in.read(text.data(), tail);
  const std::size_t end = text.find_last_of('\n');  // a row being written is not used
  if (end == std::string::npos || end == 0) return std::nullopt;
  const std::size_t begin = text.find_last_of('\n', end - 1);
  if (begin == std::string::npos) return std::nullopt;
  const std::string row = text.substr(begin + 1, end - begin - 1);
  try {
    return std::stod(row.substr(0, row.find(',')));
  } catch (const std::exception&) {
    return std::nullopt;  // the header row
  }
}

}  // namespace

std::optional<double> CaseJob::seconds_left() const {
  if (state_ != CaseState::running || stage_ != "run" || !definition_.end_time) return std::nullopt;
  const std::optional<double> t = last_glstat_time(folder_ / "results" / "glstat.csv");
  if (!t) return std::nullopt;
  const double done = std::min(1.0, *t / *definition_.end_time);
  if (done < 0.01) return std::nullopt;
  const double run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started_).count();
  return run_seconds * (1.0 - done) / done;
}

void CaseJob::start() {
  started_ = std::chrono::steady_clock::now();
  state_ = CaseState::running;
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) return fail("prepare", std::nullopt, "cannot create " + folder_.string() + ": " + ec.message());
  // Unfinished from here on: nothing of an earlier run may pass for this one's.
  for (const char* stale : {"inputs.hash", "outcome.json", "results", "joined.k", "joined.joints", "joined.connections.csv",
                            "joined.connections.json", "jointgen.log", "run.log", "deck.k"})
    fs::remove_all(folder_ / stale, ec);
  fs::remove(connection_file(), ec);

  const Study& study = *setup_.study;
  const std::string connections = is_csv_file(study.connections) ? setup_.connections->with_entries(definition_.joints)
                                                                 : read_text(study.connections);  // xMCF: no joints replaced (checked before)
  if (std::string problem = write_text(connection_file(), connections); !problem.empty()) return fail("prepare", std::nullopt, problem);
  if (std::string problem = setup_.deck->write(definition_.parameters, folder_ / "deck.k"); !problem.empty())
    return fail("prepare", std::nullopt, problem);

  std::vector<std::string> arguments{"import", (folder_ / "deck.k").string(), connection_file().string(), "--resolution",
                                     definition_.resolution};
  if (!study.database.empty()) arguments.insert(arguments.end(), {"--folder", study.database.string()});
  arguments.insert(arguments.end(), {"-o", (folder_ / "joined.k").string()});
  try {
    stage_ = "jointgen";
    child_.emplace(ChildProcess::start(setup_.jointgen, arguments, {{"OMP_NUM_THREADS", std::to_string(setup_.threads)}},
                                       folder_ / "jointgen.log"));
  } catch (const std::runtime_error& e) {
    fail("jointgen", std::nullopt, e.what());
  }
}

void CaseJob::start_run() {
  std::vector<std::string> arguments{"run", (folder_ / "joined.k").string(), "-o", (folder_ / "results").string()};
  if (definition_.end_time) arguments.insert(arguments.end(), {"--end-time", fmt::format("{}", *definition_.end_time)});
  // The case's results folder is the batch's own: what is in it is an earlier run of this case,
  // even one written before runs kept a manifest.
  arguments.insert(arguments.end(), {"--quiet", "--overwrite"});
  try {
    stage_ = "run";
    run_started_ = std::chrono::steady_clock::now();
    child_.emplace(ChildProcess::start(setup_.twoscale, arguments, {{"OMP_NUM_THREADS", std::to_string(setup_.threads)}},
                                       folder_ / "run.log"));
  } catch (const std::runtime_error& e) {
    fail("run", std::nullopt, e.what());
  }
}

bool CaseJob::poll() {
  if (state_ != CaseState::running) return state_ != CaseState::waiting;
  if (!child_) return true;
  const std::optional<ExitStatus> status = child_->poll();
  if (!status) return false;
  child_.reset();
  last_status_ = status;
  if (!status->ok()) {
    const std::string reasons = stage_ == "jointgen" ? jointgen_reasons(folder_ / "joined.connections.csv") : "";
    fail(stage_, status, reasons.empty() ? last_lines(folder_ / (stage_ == "jointgen" ? "jointgen.log" : "run.log"), 1, "") : reasons);
    return true;
  }
  if (stage_ == "jointgen") {
    start_run();
    return state_ != CaseState::running;
  }
  ended_ = std::chrono::steady_clock::now();
  state_ = CaseState::finished;
  write_outcome("run", status);
  // Last: only a case that finished is ever skipped.
  if (std::string problem = write_text(folder_ / "inputs.hash", inputs_hash_ + "\n"); !problem.empty())
    failure_ = "finished, but " + problem + " (it will run again next time)";
  return true;
}

void CaseJob::terminate() {
  if (child_) child_->terminate();
}

bool CaseJob::ended_by_interrupt_signal() const {
  // A child that takes the signal and stops cleanly exits with 128 + it, as `twoscale run` does.
  return state_ == CaseState::failed && last_status_ &&
         (last_status_->signal == SIGINT || last_status_->signal == SIGTERM || last_status_->code == 128 + SIGINT ||
          last_status_->code == 128 + SIGTERM);
}

void CaseJob::interrupt() {
  if (state_ != CaseState::running && !ended_by_interrupt_signal()) return;
  if (child_) {
    child_->stop(10.0);
    child_.reset();
  }
  ended_ = std::chrono::steady_clock::now();
  state_ = CaseState::interrupted;
  reason_ = "interrupted during " + stage_;
  write_outcome(stage_, std::nullopt);
}

void CaseJob::fail(const std::string& stage, const std::optional<ExitStatus>& status, const std::string& why) {
  ended_ = std::chrono::steady_clock::now();
  state_ = CaseState::failed;
  reason_ = (stage == "prepare" ? std::string("preparing its inputs") : stage) + (status ? " " + status->to_string() : "") +
            (why.empty() ? "" : ": " + why);
  failure_ = reason_;
  if (stage == "jointgen" || stage == "run") {
    const fs::path log = folder_ / (stage == "jointgen" ? "jointgen.log" : "run.log");
    failure_ += "\n  " + log.string() + ":\n" + last_lines(log, kLogLines, "  | ");
  }
  write_outcome(stage, status);
}

void CaseJob::write_outcome(const std::string& stage, const std::optional<ExitStatus>& status) const {
  const char* state = state_ == CaseState::finished ? "finished" : state_ == CaseState::failed ? "failed" : "interrupted";
  nlohmann::json j = {{"status", state}, {"stage", stage}, {"wall_seconds", seconds()}, {"reason", reason_}};
  if (status) j["exit_code"] = status->code, j["signal"] = status->signal;
  std::ofstream out(folder_ / "outcome.json", std::ios::binary | std::ios::trunc);
  out << j.dump(2) << '\n';
}

}  // namespace batch
