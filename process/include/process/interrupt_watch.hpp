#pragma once
// SIGINT and SIGTERM as requests to stop a run cleanly rather than kill it: blocked for the
// process from construction (made before any thread starts, so that every thread inherits the
// mask and none is killed by them), then taken at the work's own pace. A tool that polls stops
// at a clean point (a run writes its last state; jointgen writes nothing), says which signal
// stopped it and when, and exits with 128 + the signal, as a shell reports a process that a
// signal ended.
//
// Ownership: one per process, owned by the command line; what polls it (the solver's time loop,
// jointgen's loop over the connections) borrows it.

#include <csignal>

namespace process {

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

}  // namespace process
