#pragma once
// The values of a few nodes that other ranks own, fetched from their owners with plain MPI: for
// the outputs, which see the owned state only and not the link system's Tpetra import, and
// need the other end of a link that crosses the partition.

#include <mpi.h>

#include <vector>

namespace fracsim {

/// Fetches the per-node values of the nodes a rank reads but does not own (collective calls).
class RemoteNodeValues {
public:
  /// Prepares fetching `wanted` (global node ids other ranks own, without repeats), with
  /// `owner` the rank of every global node (the same on every rank) and `ownedNodes` this
  /// rank's nodes in the order of the arrays fetch() reads (collective).
  RemoteNodeValues(const std::vector<int>& wanted, const std::vector<int>& owner,
                   const std::vector<int>& ownedNodes, MPI_Comm comm);

  /// The `width` values per node of the wanted nodes, in the order given to the constructor,
  /// from each owner's `owned` (`width` values per owned node) (collective).
  std::vector<double> fetch(const double* owned, int width) const;

private:
  MPI_Comm comm_;
  std::vector<int> sendPositions_; ///< owned positions other ranks asked for, rank by rank
  std::vector<int> sendCounts_, sendOffsets_, receiveCounts_, receiveOffsets_; ///< in nodes
  std::vector<int> receivedAt_; ///< the place in `wanted` of each node as it arrives
};

} // namespace fracsim
