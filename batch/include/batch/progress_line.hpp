#pragma once
// The batch's progress line: `cases: 3 done, 2 running, 1 failed, 4 to go; ETA 12 min`. The ETA
// is the mean wall time of the cases finished in this run times the work left, shared over the
// parallel jobs ("ETA --" before the first case has finished). Ownership: plain values.

#include <optional>
#include <string>

namespace batch {

struct ProgressCounts {
  int done = 0;     ///< finished or up to date
  int running = 0;
  int failed = 0;
  int to_go = 0;    ///< not started yet
};

/// `mean_seconds`: the mean wall time of the cases finished in this run (none yet: nullopt);
/// `running_seconds`: the time the running cases have run so far, summed; `jobs` >= 1.
[[nodiscard]] std::string progress_text(const ProgressCounts& counts, std::optional<double> mean_seconds, double running_seconds,
                                        int jobs);

/// "45 s", "12 min", "2.5 h".
[[nodiscard]] std::string duration_text(double seconds);

}  // namespace batch
