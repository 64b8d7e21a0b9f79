#include "fracsim/parallel/jacobian_graph.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace fracsim {

JacobianGraph::JacobianGraph(const DofLayout& layout,
                             Kokkos::View<const LinkEnds*, DeviceType> ends)
    : layout_(layout), ends_(std::move(ends)) {}

void JacobianGraph::addCouplings(const std::vector<std::array<int, 2>>& pairs) {
  couplings_.insert(couplings_.end(), pairs.begin(), pairs.end());
  graph_ = Teuchos::null;
  offsetsValid_ = false;
}

const CrsGraph& JacobianGraph::graph() const {
  if (graph_ == Teuchos::null)
    build();
  return *graph_;
}

Teuchos::RCP<CrsMatrix> JacobianGraph::createMatrix() const {
  if (graph_ == Teuchos::null)
    build();
  auto matrix = Teuchos::rcp(new CrsMatrix(graph_));
  matrix->fillComplete();
  return matrix;
}

void JacobianGraph::build() const {
  // Each owned dof row couples to the dofs of its node, of its linked nodes and of the nodes it
  // touched by contact.
  const int numOwned = layout_.numOwnedNodes();
  std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(numOwned));
  for (int i = 0; i < numOwned; ++i)
    neighbours[i].push_back(i);
  const auto endsHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ends_);
  const int numLocalLinks = static_cast<int>(endsHost.extent(0));
  std::vector<std::array<int, 2>> pairs;
  pairs.reserve(static_cast<std::size_t>(numLocalLinks) + couplings_.size());
  for (int k = 0; k < numLocalLinks; ++k)
    pairs.push_back({endsHost(k).first, endsHost(k).second});
  for (const auto& coupling : couplings_)
    pairs.push_back({layout_.localIndex(coupling[0]), layout_.localIndex(coupling[1])});
  for (const auto& pair : pairs) {
    const int a = pair[0], b = pair[1];
    if (a < numOwned)
      neighbours[a].push_back(b);
    if (b < numOwned)
      neighbours[b].push_back(a);
  }
  using LocalGraph = CrsGraph::local_graph_device_type;
  typename LocalGraph::row_map_type::non_const_type rowPointers("row pointers", 3 * numOwned + 1);
  auto rowPointersHost = Kokkos::create_mirror_view(rowPointers);
  std::size_t entries = 0;
  rowPointersHost(0) = 0;
  for (int i = 0; i < numOwned; ++i) {
    auto& list = neighbours[i];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int d = 0; d < 3; ++d) {
      entries += 3 * list.size();
      rowPointersHost(3 * i + d + 1) = entries;
    }
  }
  typename LocalGraph::entries_type::non_const_type columns("columns", entries);
  auto columnsHost = Kokkos::create_mirror_view(columns);
  std::size_t next = 0;
  for (int i = 0; i < numOwned; ++i)
    for (int d = 0; d < 3; ++d)
      for (int j : neighbours[i])
        for (int e = 0; e < 3; ++e)
          columnsHost(next++) = 3 * j + e;
  Kokkos::deep_copy(rowPointers, rowPointersHost);
  Kokkos::deep_copy(columns, columnsHost);
  auto graph =
      Teuchos::rcp(new CrsGraph(layout_.ownedMap(), layout_.overlapMap(), rowPointers, columns));
  graph->fillComplete(layout_.ownedMap(), layout_.ownedMap());
  graph_ = graph;
}

const TangentOffsets& JacobianGraph::offsets(const CrsMatrix& tangent,
                                             const DofConstraints& constraints) const {
  if (offsetsValid_)
    return offsets_;
  // On the host, once: the graph is fixed, so are the positions of the link blocks.
  const int numOwned = layout_.numOwnedNodes();
  const auto matrix = tangent.getLocalMatrixHost();
  const auto ends = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ends_);
  const auto constrained =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), constraints.localFlags());
  auto find = [&](int row, int column) {
    for (auto e = matrix.graph.row_map(row); e < matrix.graph.row_map(row + 1); ++e)
      if (matrix.graph.entries(e) == column)
        return static_cast<int>(e);
    throw std::logic_error("JacobianGraph: a link entry is missing from the Jacobian graph");
  };
  auto linkOffsets = Kokkos::View<int* [36], DeviceType>("tangent offsets", ends.extent(0));
  auto linkOffsetsHost = Kokkos::create_mirror_view(linkOffsets);
  for (std::size_t k = 0; k < ends.extent(0); ++k)
    for (int a = 0; a < 2; ++a)
      for (int i = 0; i < 3; ++i) {
        const int row = 3 * ends(k)[a] + i;
        for (int b = 0; b < 2; ++b)
          for (int j = 0; j < 3; ++j) {
            const int column = 3 * ends(k)[b] + j;
            const bool skip = ends(k)[a] >= numOwned || constrained(row) || constrained(column);
            linkOffsetsHost(k, 6 * (3 * a + i) + 3 * b + j) = skip ? -1 : find(row, column);
          }
      }
  Kokkos::deep_copy(linkOffsets, linkOffsetsHost);
  const auto rows =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), constraints.ownedRows());
  auto diagonal = Kokkos::View<int*, DeviceType>("diagonal offsets", rows.extent(0));
  auto diagonalHost = Kokkos::create_mirror_view(diagonal);
  for (std::size_t r = 0; r < rows.extent(0); ++r)
    diagonalHost(r) = find(rows(r), rows(r));
  Kokkos::deep_copy(diagonal, diagonalHost);
  auto ownedDiagonal = Kokkos::View<int*, DeviceType>("owned diagonal offsets", 3 * numOwned);
  auto ownedDiagonalHost = Kokkos::create_mirror_view(ownedDiagonal);
  for (int row = 0; row < 3 * numOwned; ++row)
    ownedDiagonalHost(row) = constrained(row) ? -1 : find(row, row);
  Kokkos::deep_copy(ownedDiagonal, ownedDiagonalHost);
  offsets_ = {linkOffsets, diagonal, ownedDiagonal};
  offsetsValid_ = true;
  return offsets_;
}

void JacobianGraph::addToTangent(CrsMatrix& tangent, const Vector& diagonal, double factor,
                                 const CrsMatrix* matrix, const DofConstraints& constraints) const {
  const TangentOffsets& where = offsets(tangent, constraints);
  tangent.resumeFill();
  {
    const auto values = tangent.getLocalMatrixDevice().values;
    const auto ownedDiagonal = where.ownedDiagonal;
    const auto add = diagonal.getLocalViewDevice(Tpetra::Access::ReadOnly);
    Kokkos::parallel_for(
        "add diagonal", Kokkos::RangePolicy<ExecutionSpace>(0, ownedDiagonal.extent(0)),
        KOKKOS_LAMBDA(const int row) {
          if (ownedDiagonal(row) >= 0)
            values(ownedDiagonal(row)) += add(row, 0);
        });
    if (matrix != nullptr && factor != 0.0 &&
        matrix->getCrsGraph().get() != tangent.getCrsGraph().get()) {
      // A matrix built before contact grew the graph: add it row by row.
      const auto& rows = *layout_.ownedMap();
      Teuchos::Array<GlobalOrdinal> columns(matrix->getNodeMaxNumRowEntries());
      Teuchos::Array<double> rowValues(columns.size());
      for (LocalOrdinal row = 0; row < static_cast<LocalOrdinal>(rows.getNodeNumElements());
           ++row) {
        std::size_t count = 0;
        const GlobalOrdinal global = rows.getGlobalElement(row);
        matrix->getGlobalRowCopy(global, columns(), rowValues(), count);
        for (std::size_t e = 0; e < count; ++e)
          rowValues[e] *= factor;
        tangent.sumIntoGlobalValues(global, columns(0, count), rowValues(0, count));
      }
    } else if (matrix != nullptr && factor != 0.0) {
      const auto source = matrix->getLocalMatrixDevice().values;
      Kokkos::parallel_for(
          "add matrix", Kokkos::RangePolicy<ExecutionSpace>(0, values.extent(0)),
          KOKKOS_LAMBDA(const int e) { values(e) += factor * source(e); });
    }
  }
  tangent.fillComplete();
}

} // namespace fracsim
