#pragma once
// Boundary conditions, loads and initial conditions of a deck, resolved on a lattice.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/loads/time_function.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace fracsim {

/// Fixed or prescribed dofs: each selected dof of each node follows displacement * f(t).
struct DirichletCondition {
  std::string name;
  std::vector<int> nodes;
  std::array<bool, 3> dofs{false, false, false}; ///< u, v, psi
  double displacement = 0.0;                     ///< amplitude [m or rad]; 0 = fixed
  TimeFunction function;
};

/// A force and moment shared equally by the selected nodes, scaled by f(t).
struct NodalLoad {
  std::string name;
  std::vector<int> nodes;
  std::array<double, 3> totalForce{0.0, 0.0, 0.0}; ///< fx [N], fy [N], moment [N m]
  TimeFunction function;
};

/// Initial velocity of the selected nodes.
struct InitialVelocity {
  std::string name;
  std::vector<int> nodes;
  std::array<double, 3> velocity{0.0, 0.0, 0.0}; ///< vx, vy [m/s], omega [rad/s]
};

/// Everything the deck prescribes on the lattice.
struct Conditions {
  std::vector<DirichletCondition> dirichlet;
  std::vector<NodalLoad> loads;
  std::vector<InitialVelocity> initialVelocities;
};

/// The valid "Boundary Conditions" list (a template sublist per condition).
Teuchos::ParameterList boundaryConditionsValidParameters();
/// The valid "Loads" list (a template sublist per load).
Teuchos::ParameterList loadsValidParameters();
/// The valid "Initial Conditions" list (a template sublist per condition).
Teuchos::ParameterList initialConditionsValidParameters();

/// The conditions of a validated deck resolved on `lattice`; InputError naming the parameter
/// path when a region selects no cell, a node id does not exist or a dof name is unknown.
Conditions readConditions(const Teuchos::ParameterList& deck, const Lattice& lattice,
                          const std::string& path);

/// One flag per global dof (3 * node + {u, v, psi}): whether a boundary condition prescribes it.
std::vector<char> constrainedDofs(const Conditions& conditions, int numNodes);

/// The prescribed value of every constrained dof at time t, per global dof (later conditions
/// override earlier ones on shared dofs); 0 elsewhere.
std::vector<double> prescribedValues(const Conditions& conditions, int numNodes, double t);

/// The external nodal forces at time t, per global dof [N, N m].
std::vector<double> externalForces(const Conditions& conditions, int numNodes, double t);

/// The dof mask of a "Dofs" string such as "u v psi"; InputError naming `path` on an unknown
/// or repeated name.
std::array<bool, 3> parseDofs(const std::string& text, const std::string& path);

} // namespace fracsim
