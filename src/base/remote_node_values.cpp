#include "fracsim/base/remote_node_values.hpp"

#include <algorithm>
#include <numeric>

namespace fracsim {

namespace {

/// The offsets of consecutive blocks of `counts` entries.
std::vector<int> offsetsOf(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  std::partial_sum(counts.begin(), counts.end() - 1, offsets.begin() + 1);
  return offsets;
}

/// Each of `counts` (or offsets) times `width`: from nodes to their values.
std::vector<int> scaled(const std::vector<int>& counts, int width) {
  std::vector<int> values(counts);
  for (int& v : values)
    v *= width;
  return values;
}

} // namespace

RemoteNodeValues::RemoteNodeValues(const std::vector<int>& wanted, const std::vector<int>& owner,
                                   const std::vector<int>& ownedNodes, MPI_Comm comm)
    : comm_(comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  // Ask each owner for its nodes, in the order of the owners.
  receivedAt_.resize(wanted.size());
  std::iota(receivedAt_.begin(), receivedAt_.end(), 0);
  std::stable_sort(receivedAt_.begin(), receivedAt_.end(),
                   [&](int a, int b) { return owner[wanted[a]] < owner[wanted[b]]; });
  std::vector<int> asked(wanted.size());
  receiveCounts_.assign(static_cast<std::size_t>(size), 0);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    asked[i] = wanted[receivedAt_[i]];
    ++receiveCounts_[owner[asked[i]]];
  }
  receiveOffsets_ = offsetsOf(receiveCounts_);
  sendCounts_.assign(static_cast<std::size_t>(size), 0);
  MPI_Alltoall(receiveCounts_.data(), 1, MPI_INT, sendCounts_.data(), 1, MPI_INT, comm);
  sendOffsets_ = offsetsOf(sendCounts_);
  sendPositions_.resize(std::accumulate(sendCounts_.begin(), sendCounts_.end(), std::size_t{0}));
  MPI_Alltoallv(asked.data(), receiveCounts_.data(), receiveOffsets_.data(), MPI_INT,
                sendPositions_.data(), sendCounts_.data(), sendOffsets_.data(), MPI_INT, comm);
  // The ids asked for become positions among the owned nodes.
  std::vector<int> position(owner.size(), -1);
  for (std::size_t i = 0; i < ownedNodes.size(); ++i)
    position[ownedNodes[i]] = static_cast<int>(i);
  for (int& node : sendPositions_)
    node = position[node];
}

std::vector<double> RemoteNodeValues::fetch(const double* owned, int width) const {
  std::vector<double> send(sendPositions_.size() * width);
  for (std::size_t i = 0; i < sendPositions_.size(); ++i)
    std::copy_n(owned + static_cast<std::ptrdiff_t>(sendPositions_[i]) * width, width,
                send.begin() + static_cast<std::ptrdiff_t>(i) * width);
  std::vector<double> received(receivedAt_.size() * width);
  MPI_Alltoallv(send.data(), scaled(sendCounts_, width).data(), scaled(sendOffsets_, width).data(),
                MPI_DOUBLE, received.data(), scaled(receiveCounts_, width).data(),
                scaled(receiveOffsets_, width).data(), MPI_DOUBLE, comm_);
  std::vector<double> values(received.size());
  for (std::size_t i = 0; i < receivedAt_.size(); ++i)
    std::copy_n(received.begin() + static_cast<std::ptrdiff_t>(i) * width, width,
                values.begin() + static_cast<std::ptrdiff_t>(receivedAt_[i]) * width);
  return values;
}

} // namespace fracsim
