#include "fracsim/time/dynamic_state.hpp"

#include "fracsim/app/interruption.hpp"
#include "fracsim/app/simulation.hpp"
#include "fracsim/input_error.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/run_output.hpp"
#include "fracsim/io/run_times.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/parallel/contact_system.hpp"
#include "fracsim/time/fracture_state.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracsim {

DynamicState::DynamicState(IntegratorContext& c)
    : context(c), d(c.system.stateDisplacement()), v(c.system.ownedMap()), a(c.system.ownedMap()),
      mass(c.system.ownedMap()), inverseMass(c.system.ownedMap()),
      ownedConditions_(c.model.conditions, c.system.ownedNodes(), c.model.lattice.numNodes()) {
  const Model& model = c.model;
  const auto& owned = c.system.ownedNodes();
  constrained = constrainedDofs(model.conditions, model.lattice.numNodes());
  constrainedRows = ownedConditions_.constrainedRows();
  c.system.setConstrainedDofs(constrained, c.system.typicalStiffness());
  {
    const auto m = mass.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const auto velocity = v.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t i = 0; i < owned.size(); ++i) {
      m(3 * i, 0) = m(3 * i + 1, 0) = model.lattice.mass[owned[i]];
      m(3 * i + 2, 0) = model.lattice.rotaryInertia[owned[i]];
      for (int k = 0; k < 3; ++k)
        velocity(3 * i + k, 0) = 0.0;
    }
    for (const auto& initial : model.conditions.initialVelocities)
      for (std::size_t i = 0; i < owned.size(); ++i)
        if (std::binary_search(initial.nodes.begin(), initial.nodes.end(), owned[i]))
          for (int k = 0; k < 3; ++k)
            velocity(3 * i + k, 0) = initial.velocity[k];
  }
  inverseMass.reciprocal(mass);
  rayleighMass = model.time.rayleighMass;
  rayleighStiffness = model.time.rayleighStiffness;
  // K0 is needed by stiffness damping only (the critical step comes from the links).
  if (rayleighStiffness != 0.0) {
    initialStiffness = c.system.createMatrix();
    Vector zero(c.system.ownedMap()), force(c.system.ownedMap());
    c.system.internalForceAndTangent(zero, force, *initialStiffness);
  }
  energy.kinetic = kineticEnergy(v);
}

void DynamicState::externalForce(double t, Vector& force) const {
  force.putScalar(0.0);
  const auto view = force.getLocalViewHost(Tpetra::Access::ReadWrite);
  ownedConditions_.addExternalForces(t, view.data());
}

void DynamicState::prescribedRowValues(double t, std::vector<double>& values) const {
  ownedConditions_.prescribedValues(t, values);
}

void DynamicState::prescribedValues(double t, Vector& values) const {
  values.putScalar(0.0);
  ownedConditions_.setPrescribedValues(t,
                                       values.getLocalViewHost(Tpetra::Access::ReadWrite).data());
}

void DynamicState::predict(double dt, const Vector& prescribed, Vector& x) const {
  x.update(1.0, d, dt, v, 0.0);
  const auto xv = x.getLocalViewHost(Tpetra::Access::ReadWrite);
  const auto pv = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int row : constrainedRows)
    xv(row, 0) = pv(row, 0);
}

bool DynamicState::breakLinksAndRefresh(const Vector& x, double t, Vector& internal) {
  auto& fracture = context.fracture;
  if (fracture.breakLinks(x, t, fracture.maxBreaksPerSolve(), false) == 0)
    return false;
  // The cells of broken links may touch: their contact energy at d replaces part of the links'.
  const double withLinks = energy.stored + context.system.contactEnergy();
  energy.stored = context.system.internalForce(d, internal);
  context.system.commitContact();
  fracture.addEnergy(withLinks - energy.stored - context.system.contactEnergy());
  return true;
}

double DynamicState::kineticEnergy(const Vector& velocity) const {
  Vector momentum(velocity.getMap());
  momentum.elementWiseMultiply(1.0, mass, velocity, 0.0);
  return 0.5 * momentum.dot(velocity);
}

void DynamicState::dampingForce(const Vector& velocity, Vector& force) const {
  force.putScalar(0.0);
  if (rayleighStiffness != 0.0)
    initialStiffness->apply(velocity, force, Teuchos::NO_TRANS, rayleighStiffness, 0.0);
  if (rayleighMass != 0.0)
    force.elementWiseMultiply(rayleighMass, mass, velocity, 1.0);
  // Constrained dofs move as prescribed: no damping force there.
  const auto view = force.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (int row : constrainedRows)
    view(row, 0) = 0.0;
}

bool DynamicState::isFieldStep(int step, int steps) const {
  return step % context.model.output.interval == 0 || step == steps;
}

bool DynamicState::isTrackedStep(int step, int steps) const {
  return step % context.model.output.trackedInterval == 0 || step == steps;
}

void DynamicState::checkpointOrStop(int step, int steps, double t, double dt,
                                    const Vector& internalForce,
                                    const std::function<void(Checkpoint&)>& addState) {
  const std::string& scheme = context.model.time.type;
  const int signal = stopRequested(step);
  const int interval = context.model.output.checkpointInterval;
  if (signal || (interval > 0 && step % interval == 0 && step < steps)) {
    TimedScope timed(context.system.runTimes(), RunTimes::Output);
    auto& system = context.system;
    Checkpoint k;
    k.scheme = scheme;
    k.step = step;
    k.steps = steps;
    k.time = t;
    k.dt = dt;
    k.numNodes = context.model.lattice.numNodes();
    k.numLinks = context.model.lattice.numLinks();
    k.displacement = system.gatherGlobal(d);
    k.linkBroken = context.fracture.broken();
    k.breakTime = context.fracture.breakTime();
    k.fractureEnergy = context.fracture.energy();
    k.externalWork = energy.externalWork;
    k.damping = energy.damping;
    k.numerical = energy.numerical;
    k.initialEnergy = initialEnergy;
    k.startUpError = startUpError;
    if (ContactSystem* contact = system.contact()) {
      contact->committedSlips(k.slipPairs, k.slips);
      k.contactPotential = contact->committedPotential();
      k.contactDissipated = contact->dissipated();
    }
    addState(k);
    if (system.comm()->getRank() == 0)
      writeCheckpoint(context.output.path("checkpoint.h5"), k);
    system.comm()->barrier();
  }
  if (signal)
    stop(scheme, signal, step, steps, t, internalForce,
         "; go on with --restart=" + context.model.output.directory + ".failed/checkpoint.h5");
}

int DynamicState::restoreShared(const Checkpoint& k, double dt, int steps) {
  if (k.steps != steps || std::abs(k.dt - dt) > 1e-12 * dt) {
    std::ostringstream message;
    message << "--restart: the checkpoint belongs to a run of " << k.steps << " steps of " << k.dt
            << " s; this deck gives " << steps << " steps of " << dt << " s";
    throw InputError(message.str());
  }
  auto& system = context.system;
  system.scatterOwned(k.displacement, d);
  context.fracture.restore(k.linkBroken, k.breakTime, k.fractureEnergy);
  if (ContactSystem* contact = system.contact())
    contact->restore(k.slipPairs, k.slips, k.contactPotential, k.contactDissipated, k.displacement);
  energy.externalWork = k.externalWork;
  energy.damping = k.damping;
  energy.numerical = k.numerical;
  initialEnergy = k.initialEnergy;
  startUpError = k.startUpError;
  if (system.comm()->getRank() == 0)
    context.log << "fracsim: restarting after step " << k.step << " (t = " << k.time << " s)\n";
  return k.step;
}

int DynamicState::stopRequested(int step) const {
  return stopSignal(context.system.mpiComm(), step);
}

void DynamicState::stop(const std::string& scheme, int signal, int step, int steps, double t,
                        const Vector& internalForce, const std::string& more) const {
  writeNow(t, internalForce, !isFieldStep(step, steps), !isTrackedStep(step, steps));
  throw Interrupted(stopMessage(scheme, signal,
                                "step " + std::to_string(step) + " of " + std::to_string(steps), t,
                                context.model.output.directory) +
                        more,
                    signal);
}

int DynamicState::advanceCutting(const std::string& scheme, int step, int steps, double t, double h,
                                 const std::function<bool(double, double)>& advance,
                                 const Vector& internalForce) {
  const int maxCuts = context.model.deck.sublist("Time Integrator").get<int>("Maximum Step Cuts");
  double reached = t;
  // Depth-first halving: each interval either converges or is split in two.
  std::function<int(double, double, int)> interval = [&](double start, double length,
                                                         int cuts) -> int {
    if (advance(start, length)) {
      reached = start + length;
      return 1;
    }
    if (cuts == maxCuts)
      return 0;
    const int first = interval(start, 0.5 * length, cuts + 1);
    if (first == 0)
      return 0;
    const int second = interval(start + 0.5 * length, 0.5 * length, cuts + 1);
    return second == 0 ? 0 : first + second;
  };
  const int taken = interval(t, h, 0);
  if (taken > 1) {
    ++cutSteps;
    if (context.system.comm()->getRank() == 0)
      context.log << "fracsim: " << scheme << ": step " << step << " (t = " << t + h
                  << " s) did not converge; taken in " << taken << " sub-steps\n";
  }
  if (taken > 0)
    return taken;
  // The state at `reached` is good: write what step `step - 1` did not already.
  if (reached > t)
    writeNow(reached, internalForce);
  else
    writeNow(reached, internalForce, !isFieldStep(step - 1, steps),
             !isTrackedStep(step - 1, steps));
  std::ostringstream message;
  message << scheme << ": step " << step << " (t = " << t + h << " s) did not converge";
  if (maxCuts > 0)
    message << ", not even cut " << maxCuts << " times, to dt = " << std::ldexp(h, -maxCuts)
            << " s";
  message << " (Time Integrator/Maximum Step Cuts); the last good state, at t = " << reached
          << " s, is the last output";
  throw SolutionError(message.str());
}

void DynamicState::write(int step, int steps, double t, const Vector& internalForce) const {
  writeNow(t, internalForce, isFieldStep(step, steps), isTrackedStep(step, steps));
}

EnergyTerms DynamicState::currentEnergy() const {
  EnergyTerms terms = energy;
  terms.fracture = context.fracture.energy();
  terms.contact = context.system.contactEnergy();
  return terms;
}

void DynamicState::stopIfUnstable(const std::string& scheme, int step, int steps, double t,
                                  double dt, const Vector& internalForce) {
  const EnergyTerms terms = currentEnergy();
  const double error = terms.balanceError(initialEnergy);
  if (step == 1 && std::isfinite(error))
    startUpError = error;
  // A stable run's error is a small fraction of what it was given (2e-3 for the scabbing deck
  // with fracture and contact); an unstable one exceeds it within a few steps.
  const double given =
      initialEnergy + std::max(0.0, terms.externalWork) + std::max(0.0, startUpError);
  const double created = error - startUpError;
  const bool finite = std::isfinite(terms.held()) && std::isfinite(error);
  if (finite && !(created > given))
    return;
  writeNow(t, internalForce, !isFieldStep(step, steps), !isTrackedStep(step, steps));
  std::ostringstream message;
  message.precision(6);
  message << scheme << ": ";
  if (finite)
    message << "unstable at step " << step << " of " << steps << " (t = " << t
            << " s): the lattice gained " << created << " J from nowhere, more than the " << given
            << " J its initial state, loads and supports gave it";
  else
    message << "the solution became infinite or NaN at step " << step << " of " << steps
            << " (t = " << t << " s)";
  message << "; the step of " << dt
          << " s exceeds the critical step of the stiffness reached (the critical step is that "
             "of the initial stiffness; contact and large rotations stiffen the lattice): use a "
             "smaller Time Integrator/Time Step (or Central Difference/Time Step Fraction) or "
             "Contact/Penalty Stiffness. The state at that step is the last output";
  throw SolutionError(message.str());
}

void DynamicState::writeNow(double t, const Vector& internalForce, bool fields,
                            bool tracked) const {
  StepState state;
  state.fields = fields;
  state.tracked = tracked;
  if (!state.fields && !state.tracked)
    return;
  // The outputs read the state's own host views.
  const auto displacement = d.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto velocity = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto force = internalForce.getLocalViewHost(Tpetra::Access::ReadOnly);
  state.time = t;
  state.displacement = displacement.data();
  state.velocity = velocity.data();
  state.internalForce = force.data();
  state.linkBroken = &context.fracture.broken();
  state.energy = currentEnergy();
  context.output.write(state);
}

double DynamicState::criticalTimeStep() const {
  const double bound = context.system.initialStiffnessGershgorinBound();
  return bound > 0.0 ? 2.0 / std::sqrt(bound) : 1.0e300;
}

int DynamicState::stepsFor(double finalTime, double dt) {
  return std::max(1, static_cast<int>(std::ceil(finalTime / dt - 1e-9)));
}

} // namespace fracsim
