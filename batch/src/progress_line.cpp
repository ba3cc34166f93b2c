#include "batch/progress_line.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace batch {

std::string duration_text(double seconds) {
  if (seconds < 90.0) return fmt::format("{:.0f} s", seconds);
  if (seconds < 5400.0) return fmt::format("{:.0f} min", seconds / 60.0);
  return fmt::format("{:.1f} h", seconds / 3600.0);
}

std::string progress_text(const ProgressCounts& counts, std::optional<double> mean_seconds, const std::vector<RunningCase>& running,
                          int jobs) {
  bool known = true;
  double left = 0.0, estimated_total = 0.0;
  int estimated = 0;
  for (const RunningCase& r : running) {
    if (r.seconds_left) {
      left += *r.seconds_left;
      estimated_total += r.seconds + *r.seconds_left, ++estimated;
    } else if (mean_seconds) {
      left += std::max(0.0, *mean_seconds - r.seconds);
    } else {
      known = false;
    }
  }
  if (counts.to_go > 0) {
    const std::optional<double> per_case = mean_seconds ? mean_seconds
                                           : estimated > 0 ? std::optional(estimated_total / estimated)
                                                           : std::nullopt;
    if (per_case) left += *per_case * counts.to_go;
    else known = false;
  }
  const std::string eta = known ? duration_text(left / std::max(1, std::min(jobs, counts.to_go + counts.running))) : "--";
  return fmt::format("cases: {} done, {} running, {} failed, {} to go; ETA {}", counts.done, counts.running, counts.failed, counts.to_go, eta);
}

}  // namespace batch
