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

/// The loads and prescribed motions of one rank's owned rows (3 per owned node, u v psi, in
/// owned order): evaluating them costs what they touch, not a vector of every dof of the
/// lattice. `conditions` must outlive it.
class OwnedConditions {
public:
  OwnedConditions(const Conditions& conditions, const std::vector<int>& ownedNodes, int numNodes);
  /// The owned rows a boundary condition prescribes, ascending.
  const std::vector<int>& constrainedRows() const { return constrainedRows_; }
  /// Adds the external nodal forces at time t [N, N m] into `forces` (3 per owned node).
  void addExternalForces(double t, double* forces) const;
  /// The owned rows a load acts on, ascending: every other row's external force is 0.
  const std::vector<int>& loadedRows() const { return loadedRows_; }
  /// The place of owned row `row` in loadedRows(), or -1 when no load acts on it.
  int loadedSlot(int row) const;
  /// The external forces at time t of loadedRows(), in that order, summed as addExternalForces
  /// sums them (so bit for bit its values).
  void loadedRowForces(double t, std::vector<double>& forces) const;
  /// The prescribed values at time t of constrainedRows(), in that order (later conditions
  /// override earlier ones on shared dofs).
  void prescribedValues(double t, std::vector<double>& values) const;
  /// Sets the constrained rows of `rows` (3 per owned node) to their values at time t; the
  /// other rows are left as they are.
  void setPrescribedValues(double t, double* rows) const;

private:
  /// Each load's share f(t) / (its node count) at time t, in deck order.
  std::vector<double> loadShares(double t) const;
  /// One owned row of a load: forces[row] += f(t) / (its node count) * factor, the load's
  /// total force component; loads in deck order.
  struct LoadTerm {
    int row, load;
    double factor;
    int slot; ///< the row's place in loadedRows_
  };
  /// The condition of a constrained row (the last in deck order that sets it) and its amplitude.
  struct PrescribedTerm {
    int condition;
    double amplitude;
  };
  const Conditions& conditions_;
  std::vector<LoadTerm> loadTerms_;
  std::vector<int> loadedRows_;
  std::vector<int> constrainedRows_;
  std::vector<PrescribedTerm> prescribedTerms_; ///< per constrainedRows_ entry
};

/// The dof mask of a "Dofs" string such as "u v psi"; InputError naming `path` on an unknown
/// or repeated name.
std::array<bool, 3> parseDofs(const std::string& text, const std::string& path);

} // namespace fracsim
