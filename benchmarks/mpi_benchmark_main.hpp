#pragma once
// The main of the benchmarks that run on several MPI ranks: every rank takes part in every
// collective call, rank 0 reports, and the context names the ranks and the Kokkos backend.

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace fracsim::benchmarks {

/// Runs the registered benchmarks (MPI and Kokkos already initialised); only rank 0 writes
/// the result file and the table.
inline void runOnAllRanks(int argc, char** argv) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<char*> arguments(argv, argv + argc);
  if (rank != 0)
    arguments.erase(std::remove_if(arguments.begin() + 1, arguments.end(),
                                   [](const char* a) {
                                     return std::string(a).rfind("--benchmark_out", 0) == 0;
                                   }),
                    arguments.end());
  int count = static_cast<int>(arguments.size());
  benchmark::Initialize(&count, arguments.data());
  benchmark::AddCustomContext("mpi_ranks", std::to_string(size));
  benchmark::AddCustomContext("kokkos_backend", Kokkos::DefaultExecutionSpace::name());
  benchmark::AddCustomContext("kokkos_threads_per_rank",
                              std::to_string(Kokkos::DefaultExecutionSpace().concurrency()));
  if (rank == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    std::ofstream null("/dev/null");
    benchmark::ConsoleReporter quiet;
    quiet.SetOutputStream(&null);
    quiet.SetErrorStream(&null);
    benchmark::RunSpecifiedBenchmarks(&quiet);
  }
  benchmark::Shutdown();
}

} // namespace fracsim::benchmarks
