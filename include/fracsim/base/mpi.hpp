#pragma once
// MPI helpers every layer may use: the MPI communicator under the Teuchos one, a rank's number,
// and the sums over ranks that need the raw communicator (no Tpetra here).

#include <mpi.h>

namespace Teuchos {
template <typename Ordinal> class Comm;
} // namespace Teuchos

namespace fracsim {

/// The raw MPI communicator of `comm`, which must be a Teuchos::MpiComm (fracsim makes no
/// other kind): for MPI calls that Teuchos does not wrap.
MPI_Comm rawMpiComm(const Teuchos::Comm<int>& comm);

/// This process's rank in `comm`.
int rankOf(MPI_Comm comm);

/// The sum of `count` over the ranks below this one (0 on rank 0): where this rank's block of
/// rows starts when the ranks' blocks follow each other in rank order (collective).
long long sumOverLowerRanks(long long count, MPI_Comm comm);

} // namespace fracsim
