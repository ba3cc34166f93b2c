#pragma once
// The report of a study, from what its cases left in DIR: DIR/joint_peaks.csv (case, joint, peak
// force, time of peak, failed: one row per finished case and joint), DIR/summary.csv and
// DIR/summary.md (per case: status, peak and mean crush force, energy absorbed, crush
// displacement, each joint's peak, joints failed, wall time; the markdown also compares each
// case's energy with the first case's), and the plots that report.py draws from the same files
// (crush_force.png, energy.png, joint_forces_<case>.png).
//
// Cases that did not finish are marked as such, never an error. Units: N, mm, ms, N mm (mJ).
// Ownership: plain values.

#include <filesystem>
#include <string>

#include "batch/study.hpp"

namespace batch {

struct ReportOutcome {
  std::string table_problem;  ///< empty: the CSV and markdown files were written
  std::string plot_problem;   ///< empty: report.py drew every plot
  [[nodiscard]] bool ok() const { return table_problem.empty() && plot_problem.empty(); }
};

/// The plot script: TWOSCALE_REPORT_SCRIPT when set, else the installed one
/// (<prefix>/share/twoscale/report.py), else batch/report.py for the build tree's executables.
/// Throws installation::NotFound naming the places looked in.
[[nodiscard]] std::filesystem::path report_script();

/// Writes the tables, then runs `plot_script` (report_script()) on `folder` (which must hold
/// cases.json). `program` (the tool, its version and commit; empty: none) is named in summary.md.
ReportOutcome write_report(const Study& study, const std::filesystem::path& folder, const std::filesystem::path& plot_script,
                           const std::string& program = {});

}  // namespace batch
