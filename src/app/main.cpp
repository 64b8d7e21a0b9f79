// fracsim: the program. Everything but MPI start-up lives in the library (runCommandLine).

#include "fracsim/app/simulation.hpp"
#include "fracsim/base/floating_point.hpp"

#include <Tpetra_Core.hpp>
#include <mpi.h>

#include <iostream>

int main(int argc, char* argv[]) {
  fracsim::flushSubnormalsToZero();
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    // Kokkos lives inside MPI: the guard finalises Kokkos before MPI_Finalize.
    Tpetra::ScopeGuard tpetra(&argc, &argv);
    status = fracsim::runCommandLine(argc, argv, std::cout, std::cerr);
  }
  MPI_Finalize();
  return status;
}
