#pragma once
// The messages of a two-scale run spread over MPI ranks: rank 0 advances the macro domain (and
// the meso domains given to it), the other ranks their meso domains. Per macro step rank 0
// broadcasts the step (its size, the window's end, or the order to stop); it sends each remote
// meso domain the velocities of its coupling points; the domain's rank answers with a report
// (MesoReport: forces and impulses at the points, their positions, energies, stable step, a
// failure). Only interface data and totals travel. Blocking calls in a fixed order: a rank that
// fails says so in its report, rank 0 then broadcasts the stop, and nothing waits forever.
//
// Active only when the process was started by mpirun with more than one rank (Open MPI's
// OMPI_COMM_WORLD_SIZE); a plain `twoscale run` never initialises MPI. Ownership: one per
// process, created by the command line (it initialises and finalises MPI).

#include <string>
#include <vector>

namespace solver {

class MesoExchange {
 public:
  /// Initialises MPI when launched by mpirun with more than one rank; otherwise inactive.
  MesoExchange(int* argc, char*** argv);
  ~MesoExchange();
  MesoExchange(const MesoExchange&) = delete;
  MesoExchange& operator=(const MesoExchange&) = delete;

  [[nodiscard]] bool active() const { return size_ > 1; }
  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }

  /// The step order, from rank 0 to all: dt and the window's end, or stop.
  struct StepOrder {
    double dt = 0.0, end = 0.0;
    bool stop = false;
  };
  void broadcast(StepOrder& order) const;
  /// Rank 0's `value`, on every rank; a collective call (every rank waits for rank 0's answer).
  /// Inactive: `value`.
  [[nodiscard]] bool broadcast(bool value) const;
  void send(int to, int tag, const std::vector<double>& data) const;
  [[nodiscard]] std::vector<double> receive(int from, int tag) const;
  /// Stops every rank (MPI_Abort) after a failure that leaves the ranks out of step.
  [[noreturn]] void abort(const std::string& why) const;

 private:
  int rank_ = 0, size_ = 1;
  bool initialised_ = false;
};

}  // namespace solver
