// fracsim: the program. Everything but MPI start-up lives in the library (runCommandLine).

#include "fracsim/app/simulation.hpp"

#include <mpi.h>

#include <iostream>

int main(int argc, char* argv[]) {
  MPI_Init(&argc, &argv);
  const int status = fracsim::runCommandLine(argc, argv, std::cout, std::cerr);
  MPI_Finalize();
  return status;
}
