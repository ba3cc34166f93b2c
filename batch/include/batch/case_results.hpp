#pragma once
// What a report says about one case, read from its folder (DIR/<name>/): how it ended
// (outcome.json, results/messages.log), its crush force (results/bndout.csv: the prescribed
// motion of the study's crush set), its energy (results/glstat.csv) and its joints' forces
// (results/jntforc.csv).
//
// Units: the deck's consistent set (mm, ms, g): forces in N, energies in N mm (mJ), times in ms.
// Ownership: plain values.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "batch/study.hpp"

namespace batch {

/// One joint over a run: the peak of |(fx, fy, fz)| and when, and the force at the end.
struct JointPeak {
  std::int64_t joint = 0;
  double peak_force = 0.0, time_of_peak = 0.0, final_force = 0.0;
  double broken_bonds = 0.0;  ///< at the end
  /// The joint has let go: it has torn (bonds broken) and its force at the end is below 10 % of
  /// its peak. A joint that merely carries less at the end than it once did (a fastener whose
  /// clearance opened again) has not failed.
  [[nodiscard]] bool failed() const { return broken_bonds > 0.0 && peak_force > 0.0 && final_force < 0.1 * peak_force; }
};

struct CaseResults {
  /// "finished" (normal termination), "failed", "interrupted", "not run".
  std::string status = "not run";
  std::string reason;                      ///< why not finished (from outcome.json), or empty
  std::optional<double> peak_crush_force;  ///< N: the largest crush force (minus the reaction's component)
  std::optional<double> energy_absorbed;   ///< N mm: external work in glstat.csv's last row
  std::optional<double> energy_time;       ///< ms: the time of that row
  /// The run's energy accounting error, relative: the largest |energy_ratio - 1| over the last
  /// half of glstat.csv's rows (the first rows of a start are ratios of small numbers).
  std::optional<double> energy_error;
  std::optional<double> wall_seconds;      ///< the case's wall time (jointgen and run), measured by the batch
  std::vector<JointPeak> joints;           ///< by joint id

  /// mm: speed * energy_time, when the case has a speed.
  [[nodiscard]] std::optional<double> crush_displacement(const CaseDefinition& c) const;
  /// N: energy absorbed / crush displacement.
  [[nodiscard]] std::optional<double> mean_crush_force(const CaseDefinition& c) const;
  [[nodiscard]] std::size_t joints_failed() const;
};

/// Reads what there is of a case of `study` in `case_folder`; missing files leave their values empty.
CaseResults read_case_results(const std::filesystem::path& case_folder, const Study& study);

/// The peaks of each joint in a jntforc.csv (`time,joint,fx,fy,fz,...`), by joint id.
std::vector<JointPeak> joint_peaks(const std::filesystem::path& jntforc);

}  // namespace batch
