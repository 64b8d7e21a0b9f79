// The dof layout and the prescribed dofs of parallel/, on their own: every dof scattered to its
// owner comes back whole, the kernels' gathers read each ghost's value from its owner, and the
// prescribed rows are the ones a hand count of the layout gives. On 1 and 2 ranks, with the
// nodes dealt out in turn (a layout Tpetra cannot store as a contiguous map).

#include "fracsim/geometry/dof_numbering.hpp"
#include "fracsim/parallel/dof_constraints.hpp"
#include "fracsim/parallel/dof_layout.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace fracsim;

namespace {

constexpr int kNodes = 11;

Teuchos::RCP<const Comm> world() {
  return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
}

/// Node n on rank n mod size.
std::vector<int> dealtOut(int size) {
  std::vector<int> owner(kNodes);
  for (int n = 0; n < kNodes; ++n)
    owner[n] = n % size;
  return owner;
}

/// The ghosts of a chain n -- n + 1: the neighbours of owned nodes that another rank owns.
std::vector<int> chainGhosts(const std::vector<int>& owner, int rank) {
  std::vector<int> ghosts;
  for (int n = 0; n + 1 < kNodes; ++n)
    if ((owner[n] == rank) != (owner[n + 1] == rank))
      ghosts.push_back(owner[n] == rank ? n + 1 : n);
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  return ghosts;
}

/// A value that names its dof.
double valueOf(int node, int component) {
  return 10.0 * node + component + 0.5;
}

std::vector<double> namedValues() {
  std::vector<double> values(3 * kNodes);
  for (int n = 0; n < kNodes; ++n)
    for (int c = 0; c < 3; ++c)
      values[3 * n + c] = valueOf(n, c);
  return values;
}

/// Expects the gathered `x` to hold valueOf (times `factor`) at every local dof of `layout`.
void expectNamedLocalValues(const DofLayout& layout, const DofLayout::Gathered& x,
                            double factor = 1.0) {
  const auto& nodes = layout.localNodes();
  ASSERT_EQ(x.extent(0), 3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(x(3 * i + c), factor * valueOf(nodes[i], c)) << "node " << nodes[i];
}

} // namespace

TEST(DofLayout, OwnedNodesThenGhostsInLocalOrder) {
  const auto comm = world();
  const int rank = comm->getRank(), size = comm->getSize();
  const auto owner = dealtOut(size);
  const auto ghosts = chainGhosts(owner, rank);
  const DofLayout layout(owner, ghosts, comm);
  std::vector<int> expected;
  for (int n = rank; n < kNodes; n += size)
    expected.push_back(n);
  EXPECT_EQ(layout.ownedNodes(), expected);
  expected.insert(expected.end(), ghosts.begin(), ghosts.end());
  EXPECT_EQ(layout.localNodes(), expected);
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(layout.localIndex(expected[i]), static_cast<int>(i));
  EXPECT_EQ(layout.ownedMap()->getGlobalNumElements(), 3u * kNodes);
  EXPECT_EQ(layout.overlapMap()->getNodeNumElements(), 3 * expected.size());
}

TEST(DofLayout, ScatterThenGatherGivesBackEveryDof) {
  const auto comm = world();
  const auto owner = dealtOut(comm->getSize());
  const DofLayout layout(owner, chainGhosts(owner, comm->getRank()), comm);
  const auto global = namedValues();
  Vector owned(layout.ownedMap());
  layout.scatterOwned(global, owned);
  {
    const auto view = owned.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto& nodes = layout.ownedNodes();
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(view(3 * i + c, 0), valueOf(nodes[i], c));
  }
  EXPECT_EQ(layout.gatherGlobal(owned), global);
}

TEST(DofLayout, GatherReadsEachGhostFromItsOwner) {
  const auto comm = world();
  const auto owner = dealtOut(comm->getSize());
  DofLayout layout(owner, chainGhosts(owner, comm->getRank()), comm);
  const auto global = namedValues();
  std::vector<double> negated(global.size());
  std::transform(global.begin(), global.end(), negated.begin(), [](double v) { return -v; });
  // Any vector of the owned map, and the state's displacement, whose gather imports the ghosts
  // only; the previous slot alongside.
  Vector other(layout.ownedMap()), previous(layout.ownedMap());
  Vector state = layout.stateDisplacement();
  layout.scatterOwned(global, other);
  layout.scatterOwned(global, state);
  layout.scatterOwned(negated, previous);
  expectNamedLocalValues(layout, layout.gather(state, DofLayout::Slot::Current));
  const auto old = layout.gather(previous, DofLayout::Slot::Previous);
  expectNamedLocalValues(layout, layout.gather(other, DofLayout::Slot::Current));
  expectNamedLocalValues(layout, old, -1.0);
  // Gathering another vector must not have overwritten the state's ghosts.
  expectNamedLocalValues(layout, layout.gather(state, DofLayout::Slot::Current));
}

TEST(DofLayout, RowsScatterAndGatherAtTheirDofs) {
  const auto comm = world();
  const int rank = comm->getRank();
  const auto owner = dealtOut(comm->getSize());
  const DofLayout layout(owner, chainGhosts(owner, rank), comm);
  // The v of the first owned node and the psi of the second.
  const std::vector<int> rows{1, 5};
  const auto& nodes = layout.ownedNodes();
  const auto values = layout.scatterOwnedRows(namedValues(), rows);
  EXPECT_EQ(values, (std::vector<double>{valueOf(nodes[0], 1), valueOf(nodes[1], 2)}));
  const auto global = layout.gatherGlobalRows(rows, values);
  std::vector<double> expected(3 * kNodes, 0.0);
  for (int r = 0; r < comm->getSize(); ++r) {
    expected[3 * r + 1] = valueOf(r, 1);
    expected[3 * (r + comm->getSize()) + 2] = valueOf(r + comm->getSize(), 2);
  }
  EXPECT_EQ(global, expected);
}

TEST(DofLayout, AddedGhostsComeAfterAndKeepTheOthersIndices) {
  const auto comm = world();
  const int rank = comm->getRank(), size = comm->getSize();
  const auto owner = dealtOut(size);
  DofLayout layout(owner, chainGhosts(owner, rank), comm);
  const auto before = layout.localNodes();
  // The last node, unless this rank has it already; rank 0 also asks for one it has.
  std::vector<int> added{kNodes - 1};
  if (rank == 0)
    added.push_back(0);
  layout.addGhosts(added);
  const bool had = std::find(before.begin(), before.end(), kNodes - 1) != before.end();
  ASSERT_EQ(layout.localNodes().size(), before.size() + (had ? 0 : 1));
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_EQ(layout.localIndex(before[i]), static_cast<int>(i));
  Vector owned(layout.ownedMap());
  layout.scatterOwned(namedValues(), owned);
  expectNamedLocalValues(layout, layout.gather(owned, DofLayout::Slot::Current));
}

TEST(DofNumbering, OwnedConstrainedRowsAreTheMarkedDofsOfOwnedNodes) {
  std::vector<char> constrained(3 * kNodes, 0);
  constrained[3 * 4 + 0] = constrained[3 * 4 + 2] = constrained[3 * 7 + 1] = 1;
  constrained[3 * 5 + 1] = 1; // not owned below
  // Owned nodes 2, 4, 7: rows 3 + {0, 2} of node 4 and 6 + 1 of node 7.
  EXPECT_EQ(ownedConstrainedRows(constrained, {2, 4, 7}), (std::vector<int>{3, 5, 7}));
  EXPECT_TRUE(ownedConstrainedRows(constrained, {0, 1}).empty());
}

TEST(DofConstraints, FlagsFollowTheLocalDofsAndTheOwnedRows) {
  const auto comm = world();
  const int rank = comm->getRank(), size = comm->getSize();
  const auto owner = dealtOut(size);
  DofLayout layout(owner, chainGhosts(owner, rank), comm);
  DofConstraints constraints(layout);
  EXPECT_EQ(constraints.ownedRows().extent(0), 0u);
  // u and psi of the first node and of the last.
  std::vector<char> constrained(3 * kNodes, 0);
  for (int node : {0, kNodes - 1})
    constrained[3 * node] = constrained[3 * node + 2] = 1;
  constraints.set(constrained, 7.0, layout);
  EXPECT_EQ(constraints.diagonal(), 7.0);
  auto expectLocalFlags = [&] {
    const auto flags =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), constraints.localFlags());
    const auto& nodes = layout.localNodes();
    ASSERT_EQ(flags.extent(0), 3 * nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(flags(3 * i + c), (nodes[i] == 0 || nodes[i] == kNodes - 1) && c != 1 ? 1 : 0)
            << "node " << nodes[i] << ", dof " << c;
  };
  expectLocalFlags();
  // Node 0 is rank 0's first owned node; the last node is its owner's last.
  std::vector<int> expected;
  if (rank == 0)
    expected = {0, 2};
  if (owner[kNodes - 1] == rank) {
    const int last = 3 * (layout.numOwnedNodes() - 1);
    expected.push_back(last);
    expected.push_back(last + 2);
  }
  const auto rows =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), constraints.ownedRows());
  EXPECT_EQ(std::vector<int>(rows.data(), rows.data() + rows.extent(0)), expected);
  // A layout that grew keeps the flags, the new ghost's too.
  layout.addGhosts({0, kNodes - 1});
  constraints.followLayout(layout);
  expectLocalFlags();
}
