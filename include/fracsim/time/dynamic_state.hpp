#pragma once
// What every dynamic scheme shares (MODEL.md section 5): the lumped mass (m, m, J), the loads and
// prescribed motions on the owned dofs, Rayleigh damping C = a0 M + a1 K0, the critical step of
// central differences, and the output of a step with its energy terms.

#include "fracsim/io/histories.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/time/integrator.hpp"

#include <functional>
#include <string>
#include <vector>

namespace fracsim {

struct Checkpoint;

/// Displacement, velocity and acceleration of the owned dofs, and the run's fixed operators.
class DynamicState {
public:
  /// Sets the lumped mass, the constrained dofs and the initial conditions at t = 0.
  explicit DynamicState(IntegratorContext& context);

  IntegratorContext& context;
  /// u, v, psi per owned node and their rates; central differences, which need no acceleration
  /// after their first half step, keep v_{n+1/2} in `a` instead (one vector fewer).
  Vector d, v, a;
  Vector mass;                              ///< lumped mass per owned dof (m, m, J)
  Vector inverseMass;                       ///< its reciprocal
  std::vector<char> constrained;            ///< per global dof
  std::vector<int> constrainedRows;         ///< local rows of the owned constrained dofs
  Teuchos::RCP<CrsMatrix> initialStiffness; ///< K0 (constrained rows and columns removed), for
                                            ///< stiffness damping only (null without it)
  double rayleighMass = 0.0, rayleighStiffness = 0.0;
  EnergyTerms energy;         ///< accumulated terms; fracture and contact live
                              ///< in their owners (currentEnergy() has them all)
  double initialEnergy = 0.0; ///< what the lattice held at t = 0 [J]
  /// The balance error after step 1: what a prescribed velocity at t = 0 gives the lattice
  /// outside the balance (the impulse of the supports at t = 0 has no reaction to book) [J].
  double startUpError = 0.0;
  int cutSteps = 0; ///< steps advanceCutting() took in sub-steps so far

private:
  OwnedConditions ownedConditions_; ///< the loads and supports of the owned rows

public:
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
  /// start-of-step internal force and stored energy; returns whether any broke (the step must
  /// then be solved again).
  bool breakLinksAndRefresh(const Vector& x, double t, Vector& internal);
  /// Every energy term now, fracture and contact included.
  EnergyTerms currentEnergy() const;
  /// Throws SolutionError (after writing the state) when the solution is not finite, or when
  /// the lattice gained more energy from nowhere since step 1 (balance error minus
  /// startUpError) than its initial state, loads and supports gave it: what an explicit
  /// scheme does when the step exceeds the critical step of the stiffness reached (contact,
  /// large rotations), long before the numbers overflow. `scheme`, the step and the time are
  /// named. At step 1 it records startUpError instead.
  void stopIfUnstable(const std::string& scheme, int step, int steps, double t, double dt,
                      const Vector& internalForce);
  /// Kinetic energy 1/2 v' M v of the owned dofs, summed over ranks [J].
  double kineticEnergy(const Vector& velocity) const;
  /// Damping force C v into `force`.
  void dampingForce(const Vector& velocity, Vector& force) const;
  /// Whether Rayleigh damping is on.
  bool damped() const { return rayleighMass != 0.0 || rayleighStiffness != 0.0; }
  /// Whether step `step` of `steps` (0: the initial state) writes fields and energies.
  bool isFieldStep(int step, int steps) const;
  /// Writes what step `step` of `steps` at time t outputs (fields and energies at the field
  /// steps, tracked rows at the tracked steps) from the current d, v, internal force and
  /// energy terms; nothing on other steps.
  void write(int step, int steps, double t, const Vector& internalForce) const;
  /// Whether step `step` of `steps` writes tracked rows.
  bool isTrackedStep(int step, int steps) const;
  /// Writes at time t the fields and energies (`fields`) and the tracked rows (`tracked`),
  /// whatever the step: the last state of a run that stops.
  void writeNow(double t, const Vector& internalForce, bool fields = true,
                bool tracked = true) const;
  /// The signal that asked to stop after step `step` (collective: every rank, every step), or 0.
  int stopRequested(int step) const;
  /// Stops after step `step`: writes what that step did not, then throws Interrupted naming
  /// `scheme`, the signal and the time, followed by `more`.
  [[noreturn]] void stop(const std::string& scheme, int signal, int step, int steps, double t,
                         const Vector& internalForce, const std::string& more = "") const;

  /// After step `step` of `steps` of `dt` (written as usual): writes checkpoint.h5 when
  /// Output/Checkpoint Interval asks for one or SIGINT/SIGTERM asked to stop (`addState` adds the
  /// scheme's own vectors to the shared state), then stops if asked (collective).
  void checkpointOrStop(int step, int steps, double t, double dt, const Vector& internalForce,
                        const std::function<void(Checkpoint&)>& addState);
  /// Takes the state every scheme shares (d, links, energy accumulators, contact) from the
  /// checkpoint of a run of the same `steps` of `dt`, which it checks; returns the step it was
  /// written after.
  int restoreShared(const Checkpoint& checkpoint, double dt, int steps);

  /// 2 / omega_max for the lumped mass and K0, with omega_max^2 bounded from above by the
  /// Gershgorin bound of M^-1/2 K0 M^-1/2 over the free dofs (a guaranteed bound, exact for one
  /// free dof) [s].
  double criticalTimeStep() const;

  /// The number of equal steps that covers Final Time with steps no longer than dt.
  static int stepsFor(double finalTime, double dt);

  /// Takes step `step` of an implicit scheme, [t, t + h], by `advance(t, h)` (which returns
  /// false, leaving the state as it was, when its Newton solve did not converge), halving a step
  /// that does not converge into two, up to `Time Integrator/Maximum Step Cuts` times. Returns
  /// the number of sub-steps taken (1 without a cut; a cut step is logged and counted in
  /// cutSteps); when even the smallest sub-step fails,
  /// writes the last good state and throws SolutionError naming `scheme`, the step and the
  /// time reached.
  int advanceCutting(const std::string& scheme, int step, int steps, double t, double h,
                     const std::function<bool(double, double)>& advance,
                     const Vector& internalForce);
};

} // namespace fracsim
