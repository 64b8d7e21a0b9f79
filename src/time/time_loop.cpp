#include "fracsim/time/time_loop.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/run_times.hpp"
#include "fracsim/base/stop_signals.hpp"
#include "fracsim/geometry/lattice.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/output_settings.hpp"
#include "fracsim/io/progress.hpp"
#include "fracsim/io/run_output.hpp"
#include "fracsim/parallel/contact_system.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/time/fracture_state.hpp"
#include "fracsim/time/time_settings.hpp"

#include <mpi.h>

#include <cmath>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// The settings of a run that never repartitions.
const RebalanceSettings kNoRebalancing;

} // namespace

TimeLoop::TimeLoop(RunContext& run, Stepper& stepper)
    : run_(run), stepper_(stepper), traits_(stepper.traits()), state_(run.system),
      cutSteps_(run.earlierCutSteps),
      monitor_(run.rebalancing != nullptr ? *run.rebalancing : kNoRebalancing,
               run.system.mpiComm()) {}

std::unique_ptr<Repartition> TimeLoop::run() {
  plan_ = stepper_.initialize(run_, state_);
  // A restart takes the state after its step instead (the histories up to it are copied).
  int first = 0;
  if (run_.restart) {
    first = restoreShared(*run_.restart);
    stepper_.restore(*run_.restart);
    run_.restart.reset();
  }
  stepper_.start(first);
  if (first == 0) {
    if (traits_.checksEnergyBalance)
      initialEnergy_ = currentEnergy().held();
    write(0, stepper_.stepTime(0));
  }
  // A repartitioned run goes on with the progress of its first partition.
  if (!run_.repartitioned)
    run_.progress.start(plan_.steps, stepper_.stepTime(plan_.steps));
  monitor_.start(first, ownWork(false));
  int last = plan_.steps;
  for (int n = first; n < plan_.steps; ++n) {
    const double next = stepper_.stepTime(n + 1);
    advance(n + 1, n * plan_.dt, plan_.dt);
    // The step the stepper ends on is the run's last: written as one.
    const bool end = stepper_.reachedEnd();
    if (end)
      writeNow(next, true, true);
    else
      write(n + 1, next);
    if (traits_.checksEnergyBalance)
      stopIfUnstable(n + 1, next);
    checkpointOrStop(n + 1, next);
    run_.progress.step(n + 1, next);
    if (end) {
      last = n + 1;
      break;
    }
    if (n + 1 < plan_.steps && monitor_.windowEnds(n + 1) && monitor_.due(n + 1, ownWork(true)))
      if (auto repartitioned = repartition(n + 1, next))
        return repartitioned;
  }
  run_.progress.finish();
  if (run_.system.comm()->getRank() == 0)
    stepper_.finish(run_.log, last, cutSteps_);
  return nullptr;
}

RankWork TimeLoop::ownWork(bool withCounts) const {
  RankWork work;
  if (const RunTimes* times = run_.system.runTimes()) {
    work.linkSeconds = times->seconds(RunTimes::Forces) + times->seconds(RunTimes::Solve) +
                       times->seconds(RunTimes::Fracture);
    work.contactSeconds = times->seconds(RunTimes::Contact);
  }
  if (!withCounts)
    return work;
  const auto& broken = run_.fracture.broken();
  for (const int k : run_.system.localLinks())
    if (!broken[static_cast<std::size_t>(k)])
      work.links += 1.0;
  if (const ContactSystem* contact = run_.system.contact())
    work.touching = contact->touchingPairsHere();
  return work;
}

std::unique_ptr<Repartition> TimeLoop::repartition(int step, double t) const {
  const Lattice& lattice = run_.lattice;
  std::vector<int> touching(static_cast<std::size_t>(lattice.numNodes()), 0);
  if (const ContactSystem* contact = run_.system.contact())
    contact->countTouchingPairs(touching);
  MPI_Allreduce(MPI_IN_PLACE, touching.data(), static_cast<int>(touching.size()), MPI_INT, MPI_SUM,
                run_.system.mpiComm());
  auto next = std::make_unique<Repartition>();
  const auto work = nodeWork(lattice, run_.fracture.broken(), touching, monitor_.lastWindow(),
                             monitor_.lastWindowSteps());
  next->owner = repartitionedOwner(lattice, run_.system.gatherGlobal(state_.displacement), work,
                                   run_.system.comm()->getSize());
  const std::vector<int>& owner = run_.system.owner();
  for (std::size_t i = 0; i < owner.size(); ++i)
    next->movedCells += owner[i] != next->owner[i] ? 1 : 0;
  // Worth a rebuild and a new fields file only when the weights promise a shorter step (Least
  // Gain). Every rank computed the same owners from the same values: they agree without a
  // message.
  const int parts = run_.system.comm()->getSize();
  const double now = slowestPhases(owner, work, parts);
  const double then = slowestPhases(next->owner, work, parts);
  next->predictedGain = now > 0.0 ? 1.0 - then / now : 0.0;
  if (next->movedCells == 0 || next->predictedGain < monitor_.settings().leastGain)
    return nullptr;
  next->state = currentState(step, t);
  next->cutSteps = cutSteps_;
  next->imbalance = monitor_.lastImbalance();
  next->windowSteps = monitor_.lastWindowSteps();
  return next;
}

void TimeLoop::advance(int step, double t, double h) {
  const std::string& scheme = traits_.name;
  if (!traits_.cutsSteps) {
    if (!stepper_.takeStep(step, t, h, isFieldStep(step)))
      throw SolutionError(scheme + ": " + traits_.stepName + " " + std::to_string(step) +
                          " did not converge");
    return;
  }
  const int maxCuts = run_.time.maxStepCuts;
  double reached = t;
  // Depth-first halving: each interval either converges or is split in two.
  std::function<int(double, double, int)> interval = [&](double start, double length,
                                                         int cuts) -> int {
    if (stepper_.takeStep(step, start, length, isFieldStep(step))) {
      reached = start + length;
      return 1;
    }
    if (cuts == maxCuts)
      return 0;
    const int firstHalf = interval(start, 0.5 * length, cuts + 1);
    if (firstHalf == 0)
      return 0;
    const int secondHalf = interval(start + 0.5 * length, 0.5 * length, cuts + 1);
    return secondHalf == 0 ? 0 : firstHalf + secondHalf;
  };
  const int taken = interval(t, h, 0);
  if (taken > 1) {
    ++cutSteps_;
    if (run_.system.comm()->getRank() == 0)
      run_.log << "fracsim: " << scheme << ": step " << step << " (t = " << t + h
               << " s) did not converge; taken in " << taken << " sub-steps\n";
  }
  if (taken > 0)
    return;
  // The state at `reached` is good: write what step `step - 1` did not already.
  if (reached > t)
    writeNow(reached, true, true);
  else
    writeNow(reached, !isFieldStep(step - 1), !isTrackedStep(step - 1));
  std::ostringstream message;
  message << scheme << ": step " << step << " (t = " << t + h << " s) did not converge";
  if (maxCuts > 0)
    message << ", not even cut " << maxCuts << " times, to dt = " << std::ldexp(h, -maxCuts)
            << " s";
  message << " (Time Integrator/Maximum Step Cuts); the last good state, at t = " << reached
          << " s, is the last output";
  throw SolutionError(message.str());
}

bool TimeLoop::isFieldStep(int step) const {
  return traits_.writesEveryStep || step % run_.output.interval == 0 || step == plan_.steps;
}

bool TimeLoop::isTrackedStep(int step) const {
  return traits_.writesEveryStep || step % run_.output.trackedInterval == 0 || step == plan_.steps;
}

void TimeLoop::write(int step, double t) const {
  writeNow(t, isFieldStep(step), isTrackedStep(step));
}

void TimeLoop::writeNow(double t, bool fields, bool tracked) const {
  StepState step;
  step.fields = fields;
  step.tracked = tracked;
  if (!step.fields && !step.tracked)
    return;
  // The outputs read the state's own host views.
  const auto displacement = state_.displacement.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto velocity = state_.velocity.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto force = state_.internalForce.getLocalViewHost(Tpetra::Access::ReadOnly);
  step.time = t;
  step.displacement = displacement.data();
  step.velocity = state_.atRest ? nullptr : velocity.data();
  step.internalForce = force.data();
  step.linkBroken = &run_.fracture.broken();
  step.reactionRows = &state_.supportRows;
  step.reaction = state_.supportReaction.data();
  step.loadFactor = state_.loadFactor;
  step.energy = currentEnergy();
  run_.outputs.write(step);
}

EnergyTerms TimeLoop::currentEnergy() const {
  EnergyTerms terms = state_.energy;
  terms.fracture = run_.fracture.energy();
  terms.contact = run_.system.contactEnergy();
  return terms;
}

void TimeLoop::stopIfUnstable(int step, double t) {
  const EnergyTerms terms = currentEnergy();
  const double error = terms.balanceError(initialEnergy_);
  if (step == 1 && std::isfinite(error))
    startUpError_ = error;
  // A stable run's error is a small fraction of what it was given (2e-3 for the scabbing deck
  // with fracture and contact); an unstable one exceeds it within a few steps.
  const double given =
      initialEnergy_ + std::max(0.0, terms.externalWork) + std::max(0.0, startUpError_);
  const double created = error - startUpError_;
  const bool finite = std::isfinite(terms.held()) && std::isfinite(error);
  if (finite && !(created > given))
    return;
  writeNow(t, !isFieldStep(step), !isTrackedStep(step));
  std::ostringstream message;
  message.precision(6);
  message << traits_.name << ": ";
  if (finite)
    message << "unstable at step " << step << " of " << plan_.steps << " (t = " << t
            << " s): the lattice gained " << created << " J from nowhere, more than the " << given
            << " J its initial state, loads and supports gave it";
  else
    message << "the solution became infinite or NaN at step " << step << " of " << plan_.steps
            << " (t = " << t << " s)";
  message << "; the step of " << plan_.dt
          << " s exceeds the critical step of the stiffness reached (the critical step is that "
             "of the initial stiffness; contact and large rotations stiffen the lattice): use a "
             "smaller Time Integrator/Time Step (or Central Difference/Time Step Fraction) or "
             "Contact/Penalty Stiffness. The state at that step is the last output";
  throw SolutionError(message.str());
}

void TimeLoop::checkpointOrStop(int step, double t) {
  const int signal = stopSignal(run_.system.mpiComm(), step);
  const int interval = run_.output.checkpointInterval;
  if (traits_.restartable &&
      (signal || (interval > 0 && step % interval == 0 && step < plan_.steps)))
    writeCheckpoint(step, t);
  if (!signal)
    return;
  // Stops after this step: writes what it did not, then says where the run stopped.
  writeNow(t, !isFieldStep(step), !isTrackedStep(step));
  std::string message = stopMessage(traits_.name, signal,
                                    traits_.stepName + " " + std::to_string(step) + " of " +
                                        std::to_string(plan_.steps),
                                    t, run_.output.directory);
  if (traits_.restartable)
    message += "; go on with --restart=" + run_.output.directory + ".failed/checkpoint.h5";
  throw Interrupted(message, signal);
}

void TimeLoop::writeCheckpoint(int step, double t) const {
  TimedScope timed(run_.system.runTimes(), RunTimes::Output);
  const Checkpoint checkpoint = currentState(step, t);
  if (run_.system.comm()->getRank() == 0)
    fracsim::writeCheckpoint(run_.outputs.path("checkpoint.h5"), checkpoint);
  run_.system.comm()->barrier();
}

Checkpoint TimeLoop::currentState(int step, double t) const {
  const LinkSystem& system = run_.system;
  Checkpoint checkpoint;
  checkpoint.scheme = traits_.name;
  checkpoint.step = step;
  checkpoint.steps = plan_.steps;
  checkpoint.time = t;
  checkpoint.dt = plan_.dt;
  checkpoint.numNodes = run_.lattice.numNodes();
  checkpoint.numLinks = run_.lattice.numLinks();
  checkpoint.deckFingerprint = run_.deckFingerprint;
  checkpoint.displacement = system.gatherGlobal(state_.displacement);
  checkpoint.linkBroken = run_.fracture.broken();
  checkpoint.breakTime = run_.fracture.breakTime();
  checkpoint.fractureEnergy = run_.fracture.energy();
  checkpoint.externalWork = state_.energy.externalWork;
  checkpoint.damping = state_.energy.damping;
  checkpoint.numerical = state_.energy.numerical;
  checkpoint.initialEnergy = initialEnergy_;
  checkpoint.startUpError = startUpError_;
  if (const ContactSystem* contact = system.contact()) {
    contact->committedSlips(checkpoint.slipPairs, checkpoint.slips);
    checkpoint.contactPotential = contact->committedPotential();
    checkpoint.contactDissipated = contact->dissipated();
  }
  stepper_.save(checkpoint);
  return checkpoint;
}

int TimeLoop::restoreShared(const Checkpoint& checkpoint) {
  if (checkpoint.steps != plan_.steps || std::abs(checkpoint.dt - plan_.dt) > 1e-12 * plan_.dt) {
    std::ostringstream message;
    message << "--restart: the checkpoint belongs to a run of " << checkpoint.steps << " steps of "
            << checkpoint.dt << " s; this deck gives " << plan_.steps << " steps of " << plan_.dt
            << " s";
    throw InputError(message.str());
  }
  LinkSystem& system = run_.system;
  system.scatterOwned(checkpoint.displacement, state_.displacement);
  run_.fracture.restore(checkpoint.linkBroken, checkpoint.breakTime, checkpoint.fractureEnergy);
  if (ContactSystem* contact = system.contact())
    contact->restore(checkpoint.slipPairs, checkpoint.slips, checkpoint.contactPotential,
                     checkpoint.contactDissipated, checkpoint.displacement);
  state_.energy.externalWork = checkpoint.externalWork;
  state_.energy.damping = checkpoint.damping;
  state_.energy.numerical = checkpoint.numerical;
  initialEnergy_ = checkpoint.initialEnergy;
  startUpError_ = checkpoint.startUpError;
  if (system.comm()->getRank() == 0 && !run_.repartitioned)
    run_.log << "fracsim: restarting after step " << checkpoint.step << " (t = " << checkpoint.time
             << " s)\n";
  return checkpoint.step;
}

} // namespace fracsim
