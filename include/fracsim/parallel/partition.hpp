#pragma once
// Which rank owns which nodes and links. Every rank holds the whole lattice; ownership decides
// who computes and who writes. Every rank computes the same partition without communication.

#include "fracsim/geometry/lattice.hpp"

#include <vector>

namespace fracsim {

/// The owner of every node: recursive coordinate bisection into `parts` spatially compact parts
/// of near-equal size (cut across the longer side at the weighted median; ties by node id, so
/// the partition depends on nothing but the lattice and the number of parts).
std::vector<int> coordinateBisection(const Lattice& lattice, int parts);

/// The sorted ids of the nodes that `owner` gives to `rank`.
std::vector<int> nodesOwnedBy(const std::vector<int>& owner, int rank);

/// The node ids rank `rank` of `size` owns: the rank-th of `size` near-equal contiguous blocks.
std::vector<int> blockOfNodes(int numNodes, int rank, int size);

/// The links owned with `ownedNodes` (sorted): those whose first node is owned.
std::vector<int> linksOfOwnedNodes(const Lattice& lattice, const std::vector<int>& ownedNodes);

} // namespace fracsim
