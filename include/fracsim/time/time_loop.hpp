#pragma once
// The one time loop of every scheme (after Tempus's IntegratorBasic): start or restart, the
// steps with their cutting, the output steps, the energy-balance check, checkpoints, stop
// signals and progress. The scheme itself is a Stepper.

#include "fracsim/io/checkpoint.hpp"
#include "fracsim/parallel/rebalancing.hpp"
#include "fracsim/time/run_context.hpp"
#include "fracsim/time/stepper.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fracsim {

/// Where a run stopped to repartition its cells, and onto which owners it goes on.
struct Repartition {
  Checkpoint state;           ///< the state after the last step taken, as a checkpoint holds it
  std::vector<int> owner;     ///< the new rank of every node
  double imbalance = 1.0;     ///< the last window's (ImbalanceMonitor::lastImbalance())
  int windowSteps = 0;        ///< the steps of that window
  int movedCells = 0;         ///< cells whose owner changes
  double predictedGain = 0.0; ///< the fraction of a step's work the weights say it saves
  int cutSteps = 0;           ///< steps taken in sub-steps until then
};

/// Runs a stepper from t = 0 (or a checkpoint) to Final Time.
class TimeLoop {
public:
  /// `run` and `stepper` must outlive the loop.
  TimeLoop(RunContext& run, Stepper& stepper);

  /// Takes every step, writing the output steps; throws SolutionError when a step cannot be
  /// completed and Interrupted when a signal asked to stop, after writing the state reached.
  /// Returns null at Final Time, or where the run stops to be repartitioned (Rebalancing) to go
  /// on, on the new owners, from the state returned.
  std::unique_ptr<Repartition> run();

  /// The steps of the run (after run()).
  const StepPlan& plan() const { return plan_; }

private:
  /// Takes the state every scheme shares (d, links, energy accumulators, contact) from the
  /// checkpoint of a run of the same steps, which it checks; returns the step it was written
  /// after.
  int restoreShared(const Checkpoint& checkpoint);
  /// Takes step `step` over [t, t + h]; a scheme that cuts steps halves a step that does not
  /// converge into two, up to Time Integrator/Maximum Step Cuts times, and when even the
  /// smallest part fails the last good state is written and SolutionError thrown.
  void advance(int step, double t, double h);
  /// Whether step `step` (0: the initial state) writes fields and energies.
  bool isFieldStep(int step) const;
  /// Whether step `step` writes tracked rows.
  bool isTrackedStep(int step) const;
  /// Writes what step `step` at time t outputs (fields and energies at the field steps, tracked
  /// rows at the tracked steps); nothing on other steps.
  void write(int step, double t) const;
  /// Writes at time t the fields and energies (`fields`) and the tracked rows (`tracked`),
  /// whatever the step: the last state of a run that stops.
  void writeNow(double t, bool fields, bool tracked) const;
  /// Every energy term now, fracture and contact included.
  EnergyTerms currentEnergy() const;
  /// Throws SolutionError (after writing the state) when the solution is not finite, or when
  /// the lattice gained more energy from nowhere since step 1 (balance error minus the start-up
  /// error) than its initial state, loads and supports gave it: what an explicit scheme does
  /// when the step exceeds the critical step of the stiffness reached (contact, large
  /// rotations), long before the numbers overflow. At step 1 it records the start-up error.
  void stopIfUnstable(int step, double t);
  /// After step `step` at time t (written as usual): writes checkpoint.h5 when Output/Checkpoint
  /// Interval asks for one or SIGINT/SIGTERM asked to stop, then stops if asked (collective).
  void checkpointOrStop(int step, double t);
  /// Writes checkpoint.h5 of the state after step `step` at time t (collective).
  void writeCheckpoint(int step, double t) const;
  /// The state after step `step` at time t, as checkpoint.h5 holds it, on every rank
  /// (collective).
  Checkpoint currentState(int step, double t) const;
  /// This rank's own work so far (Rebalancing), with the links and touching pairs it computes
  /// when `withCounts`.
  RankWork ownWork(bool withCounts) const;
  /// After step `step` at time t, at the end of a Rebalancing window whose work drifted apart:
  /// the state and the new owners, or null when the weights give the same owners or save less
  /// than Least Gain (collective).
  std::unique_ptr<Repartition> repartition(int step, double t) const;

  RunContext& run_;
  Stepper& stepper_;
  const StepperTraits traits_;
  MotionState state_;
  StepPlan plan_;
  double initialEnergy_ = 0.0; ///< what the lattice held at t = 0 [J]
  /// The balance error after step 1: what a prescribed velocity at t = 0 gives the lattice
  /// outside the balance (the impulse of the supports at t = 0 has no reaction to book) [J].
  double startUpError_ = 0.0;
  int cutSteps_ = 0; ///< steps taken in sub-steps so far
  ImbalanceMonitor monitor_;
};

} // namespace fracsim
