#pragma once
// The dofs whose values are prescribed, as the assembly needs them: the tangent gets zero rows
// and columns there and a diagonal entry (which keeps it symmetric), and the stiffness bound
// leaves them out.

#include "fracsim/parallel/dof_layout.hpp"
#include "fracsim/parallel/kokkos_device.hpp"

#include <Kokkos_Core.hpp>

#include <vector>

namespace fracsim {

/// The prescribed dofs on one rank's layout.
class DofConstraints {
public:
  /// No dof prescribed, on `layout`.
  explicit DofConstraints(const DofLayout& layout);

  /// Prescribes the dofs `constrained` marks (one flag per global dof); `diagonal` is the
  /// tangent's entry at each of them.
  void set(const std::vector<char>& constrained, double diagonal, const DofLayout& layout);
  /// Follows a layout that grew (DofLayout::addGhosts): the same flags on its local dofs.
  void followLayout(const DofLayout& layout);

  /// One flag per global dof, as set() was given it (empty before).
  const std::vector<char>& globalFlags() const { return globalFlags_; }
  /// The tangent's diagonal entry at a prescribed dof.
  double diagonal() const { return diagonal_; }
  /// 1 per prescribed local (owned and ghost) dof, 0 elsewhere.
  const Kokkos::View<char*, DeviceType>& localFlags() const { return localFlags_; }
  /// The owned rows that are prescribed, ascending.
  const Kokkos::View<int*, DeviceType>& ownedRows() const { return ownedRows_; }

private:
  std::vector<char> globalFlags_;
  double diagonal_ = 1.0;
  Kokkos::View<char*, DeviceType> localFlags_;
  Kokkos::View<int*, DeviceType> ownedRows_;
};

} // namespace fracsim
