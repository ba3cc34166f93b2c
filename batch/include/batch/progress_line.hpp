#pragma once
// The batch's progress line: `cases: 3 done, 2 running, 1 failed, 4 to go; ETA 12 min`. A running
// case's time left is its own estimate (from how far its simulation has got) or else the mean wall
// time of the cases finished in this run less what it has run; a case still to go takes that mean,
// or before any has finished the mean estimated length of the running ones. The sum is shared
// over the parallel jobs; "ETA --" while nothing can be estimated. Ownership: plain values.

#include <optional>
#include <string>
#include <vector>

namespace batch {

struct ProgressCounts {
  int done = 0;     ///< finished or up to date
  int running = 0;
  int failed = 0;
  int to_go = 0;    ///< not started yet
};

struct RunningCase {
  double seconds = 0.0;                 ///< wall time it has run so far
  std::optional<double> seconds_left;   ///< its own estimate, when it has one
};

/// `mean_seconds`: the mean wall time of the cases finished in this run (none yet: nullopt);
/// `running`: one entry per running case (counts.running of them); `jobs` >= 1.
[[nodiscard]] std::string progress_text(const ProgressCounts& counts, std::optional<double> mean_seconds,
                                        const std::vector<RunningCase>& running, int jobs);

/// "45 s", "12 min", "2.5 h".
[[nodiscard]] std::string duration_text(double seconds);

}  // namespace batch
