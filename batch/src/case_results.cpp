#include "batch/case_results.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/csv_table.hpp"

namespace batch {
namespace fs = std::filesystem;

std::optional<double> CaseResults::crush_displacement(const CaseDefinition& c) const {
  if (!c.speed || !energy_time) return std::nullopt;
  return *c.speed * *energy_time;
}

std::optional<double> CaseResults::mean_crush_force(const CaseDefinition& c) const {
  const std::optional<double> d = crush_displacement(c);
  if (!d || !energy_absorbed || !(*d > 0.0)) return std::nullopt;
  return *energy_absorbed / *d;
}

std::size_t CaseResults::joints_failed() const {
  std::size_t n = 0;
  for (const JointPeak& j : joints) n += j.failed();
  return n;
}

std::vector<JointPeak> joint_peaks(const fs::path& jntforc) {
  std::map<std::int64_t, JointPeak> by_id;
  const std::optional<CsvTable> table = CsvTable::read(jntforc);
  if (!table) return {};
  const int time = table->column("time"), joint = table->column("joint");
  const int fx = table->column("fx"), fy = table->column("fy"), fz = table->column("fz"), bonds = table->column("broken_bonds");
  for (const auto& row : table->rows()) {
    const auto t = CsvTable::number(row, time), id = CsvTable::number(row, joint);
    const auto x = CsvTable::number(row, fx), y = CsvTable::number(row, fy), z = CsvTable::number(row, fz);
    if (!t || !id || !x || !y || !z) continue;  // a row cut short by a run that stopped
    JointPeak& p = by_id[static_cast<std::int64_t>(*id)];
    p.joint = static_cast<std::int64_t>(*id);
    const double force = std::sqrt(*x * *x + *y * *y + *z * *z);
    if (force > p.peak_force) p.peak_force = force, p.time_of_peak = *t;
    p.final_force = force;
    if (const auto b = CsvTable::number(row, bonds)) p.broken_bonds = *b;
  }
  std::vector<JointPeak> peaks;
  for (const auto& [id, p] : by_id) peaks.push_back(p);
  return peaks;
}

namespace {

bool terminated_normally(const fs::path& messages) {
  std::ifstream in(messages);
  for (std::string line; std::getline(in, line);)
    if (line == "normal termination") return true;
  return false;
}

}  // namespace

CaseResults read_case_results(const fs::path& case_folder, const Study& study) {
  CaseResults r;
  const fs::path results = case_folder / "results";
  if (std::ifstream outcome(case_folder / "outcome.json"); outcome) {
    try {
      const nlohmann::json j = nlohmann::json::parse(outcome);
      r.status = j.value("status", "not run");
      r.reason = j.value("reason", "");
      if (j.contains("wall_seconds")) r.wall_seconds = j.at("wall_seconds").get<double>();
    } catch (const std::exception& e) {
      r.status = "failed", r.reason = "outcome.json: " + std::string(e.what());
    }
  }
  if (r.status == "finished" && !terminated_normally(results / "messages.log"))
    r.status = "failed", r.reason = "results/messages.log has no \"normal termination\" (results removed or edited?)";
  if (r.status == "not run" && terminated_normally(results / "messages.log")) r.status = "finished";

  if (const std::optional<CsvTable> glstat = CsvTable::read(results / "glstat.csv"); glstat && !glstat->rows().empty()) {
    const auto& last = glstat->rows().back();
    r.energy_absorbed = CsvTable::number(last, glstat->column("external_work"));
    r.energy_time = CsvTable::number(last, glstat->column("time"));
    const auto& rows = glstat->rows();
    for (std::size_t k = rows.size() / 2; k < rows.size(); ++k)
      if (const std::optional<double> ratio = CsvTable::number(rows[k], glstat->column("energy_ratio")))
        r.energy_error = std::max(r.energy_error.value_or(0.0), std::fabs(*ratio - 1.0));
  }
  if (study.crush_set) {
    if (const std::optional<CsvTable> bndout = CsvTable::read(results / "bndout.csv")) {
      const int kind = bndout->column("kind"), set = bndout->column("set");
      const int component = bndout->column(std::string("f") + axis_letter(study.crush_direction));
      for (const auto& row : bndout->rows()) {
        if (kind < 0 || row.size() <= static_cast<std::size_t>(kind) || row[static_cast<std::size_t>(kind)] != "prescribed") continue;
        const auto s = CsvTable::number(row, set), f = CsvTable::number(row, component);
        if (!s || !f || static_cast<std::int64_t>(*s) != *study.crush_set) continue;
        if (!r.peak_crush_force || -*f > *r.peak_crush_force) r.peak_crush_force = -*f;
      }
    }
  }
  r.joints = joint_peaks(results / "jntforc.csv");
  return r;
}

}  // namespace batch
