#include "fracsim/parallel/partition.hpp"

#include <algorithm>
#include <numeric>

namespace fracsim {

std::vector<int> blockOfNodes(int numNodes, int rank, int size) {
  const long long begin = static_cast<long long>(numNodes) * rank / size;
  const long long end = static_cast<long long>(numNodes) * (rank + 1) / size;
  std::vector<int> nodes(static_cast<std::size_t>(end - begin));
  std::iota(nodes.begin(), nodes.end(), static_cast<int>(begin));
  return nodes;
}

std::vector<int> linksOfOwnedNodes(const Lattice& lattice, const std::vector<int>& ownedNodes) {
  std::vector<int> links;
  for (int k = 0; k < lattice.numLinks(); ++k)
    if (std::binary_search(ownedNodes.begin(), ownedNodes.end(), lattice.linkNode1[k]))
      links.push_back(k);
  return links;
}

} // namespace fracsim
