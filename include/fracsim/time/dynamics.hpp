#pragma once
// What every dynamic scheme shares (docs/model.md, "Time integration"): the lumped mass (m, m, J),
// the loads and prescribed motions on the owned dofs, Rayleigh damping C = a0 M + a1 K0, and the
// critical step of central differences.

#include "fracsim/loads/conditions.hpp"
#include "fracsim/parallel/tpetra_types.hpp"
#include "fracsim/time/run_context.hpp"

#include <vector>

namespace fracsim {

/// The fixed operators of a dynamic run on the owned dofs, and the loads and supports there.
class Dynamics {
public:
  /// Sets the lumped mass, the constrained dofs (in the link system too) and the initial
  /// velocities of `state`, with their kinetic energy, at t = 0.
  Dynamics(RunContext& run, MotionState& state);

  /// The lumped mass per owned dof (m, m, J).
  const Vector& mass() const { return mass_; }
  /// Its reciprocal.
  const Vector& inverseMass() const { return inverseMass_; }
  /// One flag per global dof: whether a boundary condition prescribes it.
  const std::vector<char>& constrained() const { return constrained_; }
  /// The local rows of the owned constrained dofs, ascending.
  const std::vector<int>& constrainedRows() const { return ownedConditions_.constrainedRows(); }
  /// a0 of C = a0 M + a1 K0 [1/s].
  double rayleighMass() const { return rayleighMass_; }
  /// a1 of C = a0 M + a1 K0 [s].
  double rayleighStiffness() const { return rayleighStiffness_; }
  /// K0 (constrained rows and columns removed), for stiffness damping only (null without it).
  const CrsMatrix* initialStiffness() const { return initialStiffness_.get(); }

  /// External forces at time t into `force`.
  void externalForce(double t, Vector& force) const;
  /// The owned rows loads act on, ascending: every other row's external force is 0.
  const std::vector<int>& loadedRows() const { return ownedConditions_.loadedRows(); }
  /// The place of owned row `row` in loadedRows(), or -1.
  int loadedSlot(int row) const { return ownedConditions_.loadedSlot(row); }
  /// The external forces at time t of loadedRows(), in that order (externalForce's values).
  void loadedRowForces(double t, std::vector<double>& forces) const {
    ownedConditions_.loadedRowForces(t, forces);
  }
  /// Prescribed values at time t into `values` (0 at free dofs).
  void prescribedValues(double t, Vector& values) const;
  /// The prescribed values at time t of the constrained rows, in constrainedRows order.
  void prescribedRowValues(double t, std::vector<double>& values) const;
  /// The Newton guess of an implicit step: constant velocity, d + dt v, with the constrained
  /// dofs at their prescribed values.
  void predict(double dt, const Vector& prescribed, Vector& x) const;
  /// Breaks the links that violate the criterion at the converged x of an implicit step, books
  /// what they take with them (their energy at the start of the step) and refreshes the
  /// start-of-step internal force and stored energy of the state; returns whether any broke
  /// (the step must then be solved again).
  bool breakLinksAndRefresh(const Vector& x, double t);
  /// Kinetic energy 1/2 v' M v of the owned dofs, summed over ranks [J].
  double kineticEnergy(const Vector& velocity) const;
  /// Damping force C v into `force`.
  void dampingForce(const Vector& velocity, Vector& force) const;
  /// Whether Rayleigh damping is on.
  bool damped() const { return rayleighMass_ != 0.0 || rayleighStiffness_ != 0.0; }

  /// 2 / omega_max for the lumped mass and K0, with omega_max^2 bounded from above by the
  /// Gershgorin bound of M^-1/2 K0 M^-1/2 over the free dofs (a guaranteed bound, exact for one
  /// free dof) [s].
  double criticalTimeStep() const;

  /// The number of equal steps that covers Final Time with steps no longer than dt.
  static int stepsFor(double finalTime, double dt);

private:
  RunContext& run_;
  MotionState& state_;
  OwnedConditions ownedConditions_; ///< the loads and supports of the owned rows
  Vector mass_, inverseMass_;
  std::vector<char> constrained_;
  Teuchos::RCP<CrsMatrix> initialStiffness_;
  double rayleighMass_ = 0.0, rayleighStiffness_ = 0.0;
};

} // namespace fracsim
