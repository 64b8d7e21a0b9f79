#include "fracsim/parallel/dof_constraints.hpp"

#include "fracsim/geometry/dof_numbering.hpp"

namespace fracsim {

DofConstraints::DofConstraints(const DofLayout& layout)
    : localFlags_("dof constrained", 3 * layout.localNodes().size()),
      ownedRows_("owned constrained dofs", 0) {}

void DofConstraints::set(const std::vector<char>& constrained, double diagonal,
                         const DofLayout& layout) {
  globalFlags_ = constrained;
  diagonal_ = diagonal;
  auto flagsHost = Kokkos::create_mirror_view(localFlags_);
  const auto& localNodes = layout.localNodes();
  for (std::size_t i = 0; i < localNodes.size(); ++i)
    for (int component = 0; component < 3; ++component)
      flagsHost(3 * i + component) = constrained[globalDof(localNodes[i], component)] ? 1 : 0;
  Kokkos::deep_copy(localFlags_, flagsHost);
  const std::vector<int> rows = ownedConstrainedRows(constrained, layout.ownedNodes());
  ownedRows_ = Kokkos::View<int*, DeviceType>("owned constrained dofs", rows.size());
  auto rowsHost = Kokkos::create_mirror_view(ownedRows_);
  for (std::size_t r = 0; r < rows.size(); ++r)
    rowsHost(r) = rows[r];
  Kokkos::deep_copy(ownedRows_, rowsHost);
}

void DofConstraints::followLayout(const DofLayout& layout) {
  localFlags_ = Kokkos::View<char*, DeviceType>("dof constrained", 3 * layout.localNodes().size());
  if (!globalFlags_.empty())
    set(globalFlags_, diagonal_, layout);
}

} // namespace fracsim
