#pragma once
// The sparsity of the tangent, built once (owned rows, overlap columns) and grown only when
// contact couples cells that no link joins; and where each link's 6 x 6 block lands in a
// matrix's values, so that the kernels add into the values without searching.

#include "fracsim/parallel/dof_constraints.hpp"
#include "fracsim/parallel/dof_layout.hpp"
#include "fracsim/parallel/local_links.hpp"
#include "fracsim/parallel/tpetra_types.hpp"

#include <Kokkos_Core.hpp>

#include <array>
#include <vector>

namespace fracsim {

/// The places in a matrix's values of what the link kernels add: -1 where nothing is added
/// (rows of ghost nodes, prescribed rows and columns).
struct TangentOffsets {
  /// Per local link, the offsets of its 6 x 6 block, row-major (dofs u v psi of its first node,
  /// then of its second).
  Kokkos::View<int* [36], DeviceType> link;
  /// Of the diagonal entry of each prescribed owned row, in DofConstraints::ownedRows() order.
  Kokkos::View<int*, DeviceType> constrainedDiagonal;
  /// Of the diagonal entry of every owned row, -1 when prescribed.
  Kokkos::View<int*, DeviceType> ownedDiagonal;
};

/// The Jacobian graph of one rank's links and contact couplings on a dof layout.
class JacobianGraph {
public:
  /// The graph of the links with local ends `ends` on `layout` (both must outlive it); built
  /// when first asked for, so that explicit runs never pay its memory.
  JacobianGraph(const DofLayout& layout, Kokkos::View<const LinkEnds*, DeviceType> ends);

  /// Adds the couplings of the unlinked node pairs `pairs` (global ids, local in the layout
  /// already): the graph is built again when next needed, and the offsets computed again.
  void addCouplings(const std::vector<std::array<int, 2>>& pairs);

  /// The graph now: a matrix made before addCouplings() has the old one.
  const CrsGraph& graph() const;
  /// A new matrix of zeros on graph(), fill-complete.
  Teuchos::RCP<CrsMatrix> createMatrix() const;

  /// The offsets of the link blocks and diagonals in `tangent` (a matrix of graph()) with the
  /// prescribed dofs of `constraints`, computed on the first call after a change.
  const TangentOffsets& offsets(const CrsMatrix& tangent, const DofConstraints& constraints) const;
  /// Makes the next offsets() compute them again (the prescribed dofs changed).
  void invalidateOffsets() { offsetsValid_ = false; }

  /// Adds `diagonal` (per owned dof; skipped at prescribed dofs) and `factor` times `matrix` (on
  /// the same graph or an older one, e.g. K0) to `tangent`.
  void addToTangent(CrsMatrix& tangent, const Vector& diagonal, double factor,
                    const CrsMatrix* matrix, const DofConstraints& constraints) const;

private:
  /// Builds graph_ from the links and the couplings.
  void build() const;

  const DofLayout& layout_;
  Kokkos::View<const LinkEnds*, DeviceType> ends_;
  std::vector<std::array<int, 2>> couplings_; ///< global node pairs added to the graph
  mutable Teuchos::RCP<const CrsGraph> graph_;
  mutable TangentOffsets offsets_;
  mutable bool offsetsValid_ = false;
};

} // namespace fracsim
