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

std::string progress_text(const ProgressCounts& counts, std::optional<double> mean_seconds, double running_seconds, int jobs) {
  std::string eta = "--";
  if (mean_seconds) {
    // Each case still to go takes the mean; a running one the mean less what it has had.
    const double work = std::max(0.0, *mean_seconds * (counts.to_go + counts.running) - running_seconds);
    eta = duration_text(work / std::max(1, std::min(jobs, counts.to_go + counts.running)));
  }
  return fmt::format("cases: {} done, {} running, {} failed, {} to go; ETA {}", counts.done, counts.running, counts.failed, counts.to_go, eta);
}

}  // namespace batch
