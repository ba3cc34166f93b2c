#pragma once
// SIGINT and SIGTERM as requests to stop a run cleanly rather than kill it: blocked for the
// process from construction (made before any thread starts, so that every thread inherits the
// mask and none is killed by them), then taken at the time loop's pace. The run writes its last
// state, says on stderr and in messages.log which signal stopped it and when, and exits with
// 128 + the signal, as a shell reports a process that a signal ended.
//
// Ownership: one per process, owned by the command line; the time loop borrows it.

#include <csignal>

namespace solver {

class InterruptWatch {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread (and the threads it starts from now on).
  InterruptWatch();
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

  /// The SIGINT or SIGTERM that arrived since the last call, or 0. Never waits.
  [[nodiscard]] int take() const;
  /// Gives the signals back their default effect, for a command that does not poll for them; one
  /// that arrived meanwhile then acts as it would have: the process ends by it.
  void release();

 private:
  sigset_t watched_{}, previous_{};
};

}  // namespace solver
