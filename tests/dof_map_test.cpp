// The dof maps of the link system: the same ids whichever of Tpetra's two representations
// dofMap picks (the contiguous one stores no id list), so that the memory saving of the
// contiguous map can never change a row.

#include "fracsim/parallel/link_system.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <gtest/gtest.h>

#include <vector>

using namespace fracsim;

namespace {

Teuchos::RCP<const Comm> world() {
  return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
}

/// Every id of `map` in local order against 3 n + d of `nodes`.
void expectDofsOf(const Map& map, const std::vector<int>& nodes) {
  ASSERT_EQ(map.getNodeNumElements(), 3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(map.getGlobalElement(static_cast<LocalOrdinal>(3 * i + d)), 3 * nodes[i] + d)
          << "node " << nodes[i] << ", dof " << d;
}

} // namespace

TEST(DofMap, ConsecutiveBlocksInRankOrderGiveTheContiguousMap) {
  const auto comm = world();
  const int rank = comm->getRank();
  std::vector<int> nodes;
  for (int n = 5 * rank; n < 5 * rank + 5; ++n)
    nodes.push_back(n);
  const auto map = dofMap(nodes, comm);
  EXPECT_TRUE(map->isContiguous());
  expectDofsOf(*map, nodes);
  EXPECT_EQ(map->getGlobalNumElements(), 15u * comm->getSize());
}

TEST(DofMap, OtherNodeListsKeepTheirOrder) {
  const auto comm = world();
  const int rank = comm->getRank(), size = comm->getSize();
  // Blocks in reverse rank order, and a list with a gap: neither is Tpetra's contiguous layout.
  std::vector<int> reversed, gapped{0, 1, 3};
  for (int n = 4 * (size - 1 - rank); n < 4 * (size - rank); ++n)
    reversed.push_back(n);
  if (size == 1)
    std::swap(reversed[0], reversed[1]);
  const auto map = dofMap(reversed, comm);
  EXPECT_FALSE(map->isContiguous());
  expectDofsOf(*map, reversed);
  // Overlapping lists (every rank lists the same nodes) keep their ids as well.
  const auto overlap = dofMap(gapped, comm);
  EXPECT_FALSE(overlap->isContiguous());
  expectDofsOf(*overlap, gapped);
}
