#pragma once
// How dofs are numbered, in one place and without Trilinos: node n has the global dofs
// 3 n + {0: u, 1: v, 2: psi}, and a rank's owned rows are 3 i + {u, v, psi} for its i-th owned
// node (owned nodes sorted by global id).

#include <cstddef>
#include <vector>

namespace fracsim {

/// The global dof of component `component` (0 u, 1 v, 2 psi) of node `node`.
inline std::size_t globalDof(int node, int component) {
  return 3 * static_cast<std::size_t>(node) + static_cast<std::size_t>(component);
}

/// The global dof of owned row `row`, given the owned nodes in row order.
inline std::size_t globalDofOfRow(const std::vector<int>& ownedNodes, int row) {
  return globalDof(ownedNodes[static_cast<std::size_t>(row / 3)], row % 3);
}

/// Each global node's place among `ownedNodes` (its owned row is 3 times that), or -1 for a
/// node this rank does not own.
inline std::vector<int> ownedPositions(const std::vector<int>& ownedNodes, int numNodes) {
  std::vector<int> position(static_cast<std::size_t>(numNodes), -1);
  for (std::size_t i = 0; i < ownedNodes.size(); ++i)
    position[static_cast<std::size_t>(ownedNodes[i])] = static_cast<int>(i);
  return position;
}

/// The owned rows whose dof `constrained` (one flag per global dof) marks, ascending: what the
/// tangent, the solver and the boundary conditions each treat as prescribed rows.
inline std::vector<int> ownedConstrainedRows(const std::vector<char>& constrained,
                                             const std::vector<int>& ownedNodes) {
  std::vector<int> rows;
  for (std::size_t i = 0; i < ownedNodes.size(); ++i)
    for (int component = 0; component < 3; ++component)
      if (constrained[globalDof(ownedNodes[i], component)])
        rows.push_back(static_cast<int>(3 * i) + component);
  return rows;
}

} // namespace fracsim
