#include "fracsim/base/mpi.hpp"

#include <Teuchos_DefaultMpiComm.hpp>

namespace fracsim {

MPI_Comm rawMpiComm(const Teuchos::Comm<int>& comm) {
  return *dynamic_cast<const Teuchos::MpiComm<int>&>(comm).getRawMpiComm();
}

int rankOf(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

long long sumOverLowerRanks(long long count, MPI_Comm comm) {
  long long before = 0;
  MPI_Exscan(&count, &before, 1, MPI_LONG_LONG, MPI_SUM, comm);
  // MPI leaves rank 0's result undefined.
  return rankOf(comm) == 0 ? 0 : before;
}

} // namespace fracsim
