#include "batch/study_report.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "batch/case_results.hpp"
#include "batch/child_process.hpp"
#include "installation/locate.hpp"

#ifndef TWOSCALE_REPORT_SCRIPT_BUILD_TREE
#error "TWOSCALE_REPORT_SCRIPT_BUILD_TREE (batch/report.py in the source tree) must be defined by the build"
#endif
#ifndef TWOSCALE_REPORT_SCRIPT_INSTALLED
#error "TWOSCALE_REPORT_SCRIPT_INSTALLED (report.py's place in the installed data folder) must be defined by the build"
#endif
#ifndef TWOSCALE_REPORT_PYTHON
#error "TWOSCALE_REPORT_PYTHON (a python3 with matplotlib and numpy) must be defined by the build"
#endif

namespace batch {

// Below a microjoule (1e-3 N mm) a case has not absorbed energy to compare: what a run shows before
// it crushes anything is round-off (1e-21 N mm at 0.01 ms in the crash tube).
constexpr double kNoEnergy = 1e-3;
namespace fs = std::filesystem;
namespace {

std::string number(const std::optional<double>& v) { return v ? fmt::format("{:.6g}", *v) : ""; }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (const char c : s) quoted += c == '"' ? std::string("\"\"") : c == '\n' ? std::string(" ") : std::string(1, c);
  return quoted + "\"";
}

std::string markdown_text(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string("<br>") : std::string(1, c);
  return out;
}

std::string dash_if_empty(const std::string& s) { return s.empty() ? "--" : s; }

struct CaseRow {
  const CaseDefinition* definition = nullptr;
  CaseResults results;
  [[nodiscard]] bool finished() const { return results.status == "finished"; }
  [[nodiscard]] const JointPeak* joint(std::int64_t id) const {
    for (const JointPeak& j : results.joints)
      if (j.joint == id) return &j;
    return nullptr;
  }
};

// Every joint id a finished case reports, in id order.
std::vector<std::int64_t> joint_ids(const std::vector<CaseRow>& rows) {
  std::set<std::int64_t> ids;
  for (const CaseRow& r : rows)
    if (r.finished())
      for (const JointPeak& j : r.results.joints) ids.insert(j.joint);
  return {ids.begin(), ids.end()};
}

std::string joint_peaks_csv(const Study& study, const std::vector<CaseRow>& rows) {
  std::string s = "case,joint,peak_force,time_of_peak,failed\n";
  for (const CaseRow& r : rows) {
    if (!r.finished()) continue;
    for (const JointPeak& j : r.results.joints)
      s += fmt::format("{},{},{:.6g},{:.6g},{}\n", r.definition->name, csv_text(study.joint_name(j.joint)), j.peak_force, j.time_of_peak,
                       j.failed() ? 1 : 0);
  }
  return s;
}

std::string summary_csv(const Study& study, const std::vector<CaseRow>& rows) {
  const std::vector<std::int64_t> ids = joint_ids(rows);
  std::string s = "case,status,peak_crush_force,mean_crush_force,energy_absorbed,crush_displacement,joints_failed,wall_time";
  for (const std::int64_t id : ids)
    s += fmt::format(",{},{}", csv_text("peak_force_" + study.joint_name(id)), csv_text("time_of_peak_" + study.joint_name(id)));
  s += ",reason\n";
  for (const CaseRow& r : rows) {
    const CaseResults& c = r.results;
    const bool f = r.finished();
    s += fmt::format("{},{},{},{},{},{},{},{}", r.definition->name, c.status, f ? number(c.peak_crush_force) : "",
                     f ? number(c.mean_crush_force(*r.definition)) : "", f ? number(c.energy_absorbed) : "",
                     f ? number(c.crush_displacement(*r.definition)) : "", f ? std::to_string(c.joints_failed()) : "", number(c.wall_seconds));
    for (const std::int64_t id : ids) {
      const JointPeak* j = f ? r.joint(id) : nullptr;
      s += j ? fmt::format(",{:.6g},{:.6g}", j->peak_force, j->time_of_peak) : std::string(",,");
    }
    s += fmt::format(",{}\n", csv_text(c.reason));
  }
  return s;
}

std::string summary_md(const Study& study, const std::vector<CaseRow>& rows, const std::string& program) {
  std::size_t finished = 0;
  for (const CaseRow& r : rows) finished += r.finished();
  std::string s = fmt::format("# Design study {}\n\n{} cases, {} finished. Deck {}, connections {}{}.\n"
                              "Units: forces N, displacements mm, times ms, energies N mm (mJ). The end of a run is glstat.csv's last row.{}\n\n",
                              study.cases_file.filename().string(), rows.size(), finished, study.deck.string(), study.connections.string(),
                              study.database.empty() ? "" : ", joint database " + study.database.string(),
                              program.empty() ? "" : " Report by " + program + ".");
  s += "| case | status | peak crush force (N) | mean crush force (N) | energy absorbed (N mm) | crush displacement (mm) | joints failed | "
       "wall time (s) |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const CaseRow& r : rows) {
    const CaseResults& c = r.results;
    const bool f = r.finished();
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.definition->name, c.status,
                     dash_if_empty(f ? number(c.peak_crush_force) : ""), dash_if_empty(f ? number(c.mean_crush_force(*r.definition)) : ""),
                     dash_if_empty(f ? number(c.energy_absorbed) : ""), dash_if_empty(f ? number(c.crush_displacement(*r.definition)) : ""),
                     f ? std::to_string(c.joints_failed()) + " of " + std::to_string(c.joints.size()) : "--",
                     dash_if_empty(c.wall_seconds ? fmt::format("{:.1f}", *c.wall_seconds) : ""));
  }
  if (const std::vector<std::int64_t> ids = joint_ids(rows); !ids.empty()) {
    s += "\n## Joints: peak force (N) at time (ms)\n\nA joint has failed when it has torn (bonds broken) and its force at the end is below 10 % of its peak.\n\n| case |";
    for (const std::int64_t id : ids) s += fmt::format(" {} |", markdown_text(study.joint_name(id)));
    s += "\n|---|";
    for (std::size_t k = 0; k < ids.size(); ++k) s += "---|";
    s += "\n";
    for (const CaseRow& r : rows) {
      if (!r.finished()) continue;
      s += "| " + r.definition->name + " |";
      for (const std::int64_t id : ids) {
        const JointPeak* j = r.joint(id);
        s += j ? fmt::format(" {:.4g} at {:.4g}{} |", j->peak_force, j->time_of_peak, j->failed() ? " (failed)" : "") : std::string(" -- |");
      }
      s += "\n";
    }
  }
  if (rows.size() > 1) {
    const CaseRow& first = rows.front();
    const std::string base = first.definition->name;
    s += "\n## Energy absorbed against " + base + "\n\n";
    const double* e0 = first.finished() && first.results.energy_absorbed ? &*first.results.energy_absorbed : nullptr;
    for (std::size_t k = 1; k < rows.size(); ++k) {
      const CaseRow& r = rows[k];
      const double* e = r.finished() && r.results.energy_absorbed ? &*r.results.energy_absorbed : nullptr;
      const std::string& name = r.definition->name;
      if (!e0) s += fmt::format("- {}: no comparison ({} has no energy: {})\n", name, base, first.results.status);
      else if (!e) s += fmt::format("- {}: no comparison ({})\n", name, r.results.status);
      else if (std::fabs(*e0) < kNoEnergy)  // round-off of a run that has not started to crush
        s += fmt::format("- {}: no comparison ({} has absorbed no energy yet: {:.3g} N mm)\n", name, base, *e0);
      else {
        // A difference smaller than the two runs' energy accounting errors is not one.
        const double relative = (*e - *e0) / std::fabs(*e0);
        const double noise = first.results.energy_error.value_or(0.0) + r.results.energy_error.value_or(0.0);
        s += fmt::format("- {} absorbs {} energy than {}: {:.4g} against {:.4g} N mm ({:+.2g} %){}\n", name, *e >= *e0 ? "more" : "less", base,
                         *e, *e0, 100.0 * relative,
                         std::fabs(relative) < noise ? fmt::format(", within the runs' energy balance errors ({:.2g} %): no difference", 100.0 * noise)
                                                     : "");
      }
    }
  }
  std::string unfinished;
  for (const CaseRow& r : rows)
    if (!r.finished())
      unfinished += "- " + r.definition->name + " (" + r.results.status + ")" +
                    (r.results.reason.empty() ? "" : ": " + markdown_text(r.results.reason)) + "\n";
  if (!unfinished.empty()) s += "\n## Cases that did not finish\n\n" + unfinished;
  s += "\n## Plots\n\n![crush force against displacement](crush_force.png)\n\n![energy absorbed per case](energy.png)\n";
  for (const CaseRow& r : rows)
    if (r.finished() && !r.results.joints.empty())
      s += "\n![joint forces of " + r.definition->name + "](joint_forces_" + r.definition->name + ".png)\n";
  return s;
}

std::string write_text(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) return "cannot write " + temporary.string();
  }
  std::error_code ec;
  fs::rename(temporary, file, ec);
  return ec ? "cannot rename " + temporary.string() + ": " + ec.message() : "";
}

}  // namespace

fs::path report_script() {
  return installation::locate({"the report's plot script", "the file report.py", "TWOSCALE_REPORT_SCRIPT", TWOSCALE_REPORT_SCRIPT_INSTALLED,
                               TWOSCALE_REPORT_SCRIPT_BUILD_TREE, [](const fs::path& file) {
                                 std::error_code ec;
                                 return fs::is_regular_file(file, ec);
                               }});
}

ReportOutcome write_report(const Study& study, const fs::path& folder, const fs::path& plot_script, const std::string& program) {
  std::vector<CaseRow> rows;
  for (const CaseDefinition& c : study.cases) rows.push_back({&c, read_case_results(folder / c.name, study)});
  ReportOutcome outcome;
  for (const auto& [file, text] : {std::pair{"joint_peaks.csv", joint_peaks_csv(study, rows)}, std::pair{"summary.csv", summary_csv(study, rows)},
                                   std::pair{"summary.md", summary_md(study, rows, program)}})
    if (std::string problem = write_text(folder / file, text); !problem.empty() && outcome.table_problem.empty())
      outcome.table_problem = problem;
  const fs::path log = folder / "report.log";
  try {
    ChildProcess plots = ChildProcess::start(TWOSCALE_REPORT_PYTHON, {plot_script.string(), folder.string()}, {{"MPLBACKEND", "Agg"}}, log);
    if (const ExitStatus status = plots.wait(); !status.ok())
      outcome.plot_problem = "report.py " + status.to_string() + " (" + log.string() + "):\n" + last_lines(log, 5, "  ");
  } catch (const std::runtime_error& e) {
    outcome.plot_problem = e.what();
  }
  return outcome;
}

}  // namespace batch
