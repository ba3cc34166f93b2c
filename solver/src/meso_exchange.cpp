#include "solver/meso_exchange.hpp"

#include <cstdio>
#include <cstdlib>

// The C interface only: Open MPI's deprecated C++ bindings would need another library.
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>

namespace solver {

MesoExchange::MesoExchange(int* argc, char*** argv) {
  const char* world = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (!world || std::atoi(world) <= 1) return;
  MPI_Init(argc, argv);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MesoExchange::~MesoExchange() {
  if (initialised_) MPI_Finalize();
}

void MesoExchange::broadcast(StepOrder& order) const {
  double data[3] = {order.dt, order.end, order.stop ? 1.0 : 0.0};
  MPI_Bcast(data, 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  order = {data[0], data[1], data[2] != 0.0};
}

bool MesoExchange::broadcast(bool value) const {
  if (!active()) return value;
  int flag = value ? 1 : 0;
  MPI_Bcast(&flag, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return flag != 0;
}

void MesoExchange::send(int to, int tag, const std::vector<double>& data) const {
  MPI_Send(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, to, tag, MPI_COMM_WORLD);
}

std::vector<double> MesoExchange::receive(int from, int tag) const {
  MPI_Status status;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_DOUBLE, &count);
  std::vector<double> data(static_cast<std::size_t>(count));
  MPI_Recv(data.data(), count, MPI_DOUBLE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return data;
}

void MesoExchange::abort(const std::string& why) const {
  std::fprintf(stderr, "rank %d: %s\n", rank_, why.c_str());
  MPI_Abort(MPI_COMM_WORLD, 3);
  std::abort();
}

}  // namespace solver
