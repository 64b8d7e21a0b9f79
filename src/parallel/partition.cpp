#include "fracsim/parallel/partition.hpp"

#include <algorithm>
#include <numeric>

namespace fracsim {

namespace {

void bisect(const Lattice& lattice, std::vector<int>::iterator begin,
            std::vector<int>::iterator end, int firstPart, int parts, std::vector<int>& owner) {
  if (parts == 1) {
    for (auto it = begin; it != end; ++it)
      owner[*it] = firstPart;
    return;
  }
  double xmin = 1e308, xmax = -1e308, ymin = 1e308, ymax = -1e308;
  for (auto it = begin; it != end; ++it) {
    const Point2& p = lattice.nucleus[*it];
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y);
    ymax = std::max(ymax, p.y);
  }
  const bool alongX = (xmax - xmin) >= (ymax - ymin);
  const int leftParts = parts / 2;
  const auto count = end - begin;
  const auto middle = begin + count * leftParts / parts;
  std::nth_element(begin, middle, end, [&](int a, int b) {
    const double ka = alongX ? lattice.nucleus[a].x : lattice.nucleus[a].y;
    const double kb = alongX ? lattice.nucleus[b].x : lattice.nucleus[b].y;
    return ka < kb || (ka == kb && a < b);
  });
  bisect(lattice, begin, middle, firstPart, leftParts, owner);
  bisect(lattice, middle, end, firstPart + leftParts, parts - leftParts, owner);
}

} // namespace

std::vector<int> coordinateBisection(const Lattice& lattice, int parts) {
  std::vector<int> owner(static_cast<std::size_t>(lattice.numNodes()), 0);
  std::vector<int> nodes(owner.size());
  std::iota(nodes.begin(), nodes.end(), 0);
  bisect(lattice, nodes.begin(), nodes.end(), 0, std::max(1, parts), owner);
  return owner;
}

std::vector<int> nodesOwnedBy(const std::vector<int>& owner, int rank) {
  std::vector<int> nodes;
  for (std::size_t n = 0; n < owner.size(); ++n)
    if (owner[n] == rank)
      nodes.push_back(static_cast<int>(n));
  return nodes;
}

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
