// The Jacobian graph of parallel/ on its own: each owned row couples to its node and to the
// nodes linked to it, and the offsets the kernels add at are the entries of each link block's
// row and column (or -1 where a row is a ghost's or a dof is prescribed). On 1 and 2 ranks.

#include "fracsim/parallel/jacobian_graph.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <vector>

using namespace fracsim;

namespace {

constexpr int kNodes = 9;

/// The links of a chain n -- n + 1 and one chord 0 -- 2.
std::vector<std::array<int, 2>> chainLinks() {
  std::vector<std::array<int, 2>> links;
  for (int n = 0; n + 1 < kNodes; ++n)
    links.push_back({n, n + 1});
  links.push_back({0, 2});
  return links;
}

/// A rank's layout, and the local ends of the links touching its owned nodes, for the nodes
/// dealt out in turn.
struct ChainOnRanks {
  std::vector<int> owner;
  std::vector<std::array<int, 2>> links; ///< global ends of the local links
  std::unique_ptr<DofLayout> layout;
  Kokkos::View<LinkEnds*, DeviceType> ends;

  ChainOnRanks() {
    const auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
    const int rank = comm->getRank();
    for (int n = 0; n < kNodes; ++n)
      owner.push_back(n % comm->getSize());
    std::vector<int> ghosts;
    for (const auto& link : chainLinks())
      if (owner[link[0]] == rank || owner[link[1]] == rank) {
        links.push_back(link);
        for (int n : link)
          if (owner[n] != rank)
            ghosts.push_back(n);
      }
    std::sort(ghosts.begin(), ghosts.end());
    ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
    layout = std::make_unique<DofLayout>(owner, ghosts, comm);
    ends = Kokkos::View<LinkEnds*, DeviceType>("ends", links.size());
    auto host = Kokkos::create_mirror_view(ends);
    for (std::size_t k = 0; k < links.size(); ++k)
      host(k) = {layout->localIndex(links[k][0]), layout->localIndex(links[k][1])};
    Kokkos::deep_copy(ends, host);
  }

  /// The global dofs a row of owned node `node` couples to, from the link list.
  std::set<GlobalOrdinal> coupledDofs(int node) const {
    std::set<int> nodes{node};
    for (const auto& link : chainLinks())
      if (link[0] == node || link[1] == node)
        nodes.insert(link[0] == node ? link[1] : link[0]);
    std::set<GlobalOrdinal> dofs;
    for (int n : nodes)
      for (int c = 0; c < 3; ++c)
        dofs.insert(3 * n + c);
    return dofs;
  }
};

/// The global row and column of value entry `offset` of `matrix` (its row found by search).
std::array<GlobalOrdinal, 2> entryAt(const CrsMatrix& matrix, int offset) {
  const auto local = matrix.getLocalMatrixHost();
  int row = 0;
  while (static_cast<int>(local.graph.row_map(row + 1)) <= offset)
    ++row;
  return {matrix.getRowMap()->getGlobalElement(row),
          matrix.getColMap()->getGlobalElement(local.graph.entries(offset))};
}

} // namespace

TEST(JacobianGraph, EachRowCouplesItsNodeAndItsLinkedNodes) {
  const ChainOnRanks chain;
  const JacobianGraph jacobian(*chain.layout, chain.ends);
  const CrsGraph& graph = jacobian.graph();
  const auto& owned = chain.layout->ownedNodes();
  for (std::size_t i = 0; i < owned.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const GlobalOrdinal row = 3 * owned[i] + c;
      Teuchos::Array<GlobalOrdinal> columns(graph.getNumEntriesInGlobalRow(row));
      std::size_t count = 0;
      graph.getGlobalRowCopy(row, columns(), count);
      const std::set<GlobalOrdinal> found(columns.begin(), columns.begin() + count);
      EXPECT_EQ(found.size(), count) << "row " << row << " lists a column twice";
      EXPECT_EQ(found, chain.coupledDofs(owned[i])) << "row " << row;
    }
}

TEST(JacobianGraph, OffsetsAreTheEntriesOfEachLinkBlock) {
  const ChainOnRanks chain;
  const JacobianGraph jacobian(*chain.layout, chain.ends);
  // Node 0 fully prescribed, and the psi of node 4.
  std::vector<char> constrained(3 * kNodes, 0);
  constrained[0] = constrained[1] = constrained[2] = constrained[3 * 4 + 2] = 1;
  DofConstraints constraints(*chain.layout);
  constraints.set(constrained, 1.0, *chain.layout);
  const auto matrix = jacobian.createMatrix();
  const TangentOffsets& offsets = jacobian.offsets(*matrix, constraints);
  const auto link = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsets.link);
  const int rank = chain.layout->comm()->getRank();
  ASSERT_EQ(link.extent(0), chain.links.size());
  for (std::size_t k = 0; k < chain.links.size(); ++k)
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 3; ++i)
        for (int b = 0; b < 2; ++b)
          for (int j = 0; j < 3; ++j) {
            const GlobalOrdinal row = 3 * chain.links[k][a] + i;
            const GlobalOrdinal column = 3 * chain.links[k][b] + j;
            const int offset = link(k, 6 * (3 * a + i) + 3 * b + j);
            if (chain.owner[chain.links[k][a]] != rank || constrained[row] || constrained[column]) {
              EXPECT_EQ(offset, -1) << "row " << row << ", column " << column;
              continue;
            }
            ASSERT_GE(offset, 0) << "row " << row << ", column " << column;
            EXPECT_EQ(entryAt(*matrix, offset), (std::array<GlobalOrdinal, 2>{row, column}));
          }
  // The diagonals: of each prescribed owned row, and of every owned row unless prescribed.
  const auto prescribed =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsets.constrainedDiagonal);
  const auto rows =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), constraints.ownedRows());
  ASSERT_EQ(prescribed.extent(0), rows.extent(0));
  for (std::size_t r = 0; r < rows.extent(0); ++r) {
    const GlobalOrdinal row = chain.layout->ownedMap()->getGlobalElement(rows(r));
    EXPECT_EQ(entryAt(*matrix, prescribed(r)), (std::array<GlobalOrdinal, 2>{row, row}));
  }
  const auto diagonal =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsets.ownedDiagonal);
  ASSERT_EQ(diagonal.extent(0), 3 * chain.layout->ownedNodes().size());
  for (std::size_t r = 0; r < diagonal.extent(0); ++r) {
    const GlobalOrdinal row = chain.layout->ownedMap()->getGlobalElement(static_cast<int>(r));
    if (constrained[row])
      EXPECT_EQ(diagonal(r), -1);
    else
      EXPECT_EQ(entryAt(*matrix, diagonal(r)), (std::array<GlobalOrdinal, 2>{row, row}));
  }
}

TEST(JacobianGraph, AddToTangentPutsTheDiagonalAtFreeRowsOnly) {
  const ChainOnRanks chain;
  const JacobianGraph jacobian(*chain.layout, chain.ends);
  std::vector<char> constrained(3 * kNodes, 0);
  constrained[3 * 1 + 1] = 1;
  DofConstraints constraints(*chain.layout);
  constraints.set(constrained, 1.0, *chain.layout);
  const auto tangent = jacobian.createMatrix();
  Vector ones(chain.layout->ownedMap());
  ones.putScalar(2.0);
  jacobian.addToTangent(*tangent, ones, 0.0, nullptr, constraints);
  Vector diagonal(chain.layout->ownedMap());
  tangent->getLocalDiagCopy(diagonal);
  const auto view = diagonal.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t r = 0; r < view.extent(0); ++r) {
    const GlobalOrdinal row = chain.layout->ownedMap()->getGlobalElement(static_cast<int>(r));
    EXPECT_EQ(view(r, 0), constrained[row] ? 0.0 : 2.0) << "row " << row;
  }
  // Nothing but those diagonals: 3 kNodes - 1 entries of 2 over all ranks.
  EXPECT_DOUBLE_EQ(tangent->getFrobeniusNorm(), std::sqrt(4.0 * (3 * kNodes - 1)));
}

TEST(JacobianGraph, ContactCouplingsAddTheirBlocks) {
  ChainOnRanks chain;
  JacobianGraph jacobian(*chain.layout, chain.ends);
  // Nodes 3 and 6 touch (on two ranks, one on each): the ranks that own one of them add the
  // other as a ghost.
  const int rank = chain.layout->comm()->getRank();
  std::vector<std::array<int, 2>> pairs;
  std::vector<int> nodes;
  if (chain.owner[3] == rank || chain.owner[6] == rank) {
    pairs.push_back({3, 6});
    nodes = {3, 6};
  }
  chain.layout->addGhosts(nodes);
  jacobian.addCouplings(pairs);
  const CrsGraph& graph = jacobian.graph();
  for (int node : {3, 6}) {
    if (chain.owner[node] != rank)
      continue;
    const int other = node == 3 ? 6 : 3;
    auto expected = chain.coupledDofs(node);
    for (int c = 0; c < 3; ++c)
      expected.insert(3 * other + c);
    Teuchos::Array<GlobalOrdinal> columns(graph.getNumEntriesInGlobalRow(3 * node));
    std::size_t count = 0;
    graph.getGlobalRowCopy(3 * node, columns(), count);
    EXPECT_EQ(std::set<GlobalOrdinal>(columns.begin(), columns.begin() + count), expected);
  }
}
