#pragma once
// Which rank owns which nodes and links. Every rank holds the whole lattice; ownership decides
// who computes and who writes. The spatial (coordinate bisection) partition lands with the
// distributed assembly; until then ranks own contiguous blocks of node ids.

#include "fracsim/geometry/lattice.hpp"

#include <vector>

namespace fracsim {

/// The node ids rank `rank` of `size` owns: the rank-th of `size` near-equal contiguous blocks.
std::vector<int> blockOfNodes(int numNodes, int rank, int size);

/// The links owned with `ownedNodes` (sorted): those whose first node is owned.
std::vector<int> linksOfOwnedNodes(const Lattice& lattice, const std::vector<int>& ownedNodes);

} // namespace fracsim
