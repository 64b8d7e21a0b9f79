#include "fracsim/time/dynamics.hpp"

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/time/fracture_state.hpp"
#include "fracsim/time/time_settings.hpp"

#include <algorithm>
#include <cmath>

namespace fracsim {

MotionState::MotionState(LinkSystem& system)
    : displacement(system.stateDisplacement()), velocity(system.ownedMap()),
      acceleration(system.ownedMap()), internalForce(system.ownedMap()) {}

Dynamics::Dynamics(RunContext& run, MotionState& state)
    : run_(run), state_(state),
      ownedConditions_(run.conditions, run.system.ownedNodes(), run.lattice.numNodes()),
      mass_(run.system.ownedMap()), inverseMass_(run.system.ownedMap()),
      constrained_(constrainedDofs(run.conditions, run.lattice.numNodes())),
      rayleighMass_(run.time.rayleighMass), rayleighStiffness_(run.time.rayleighStiffness) {
  const Lattice& lattice = run.lattice;
  const auto& owned = run.system.ownedNodes();
  run.system.setConstrainedDofs(constrained_, run.system.typicalStiffness());
  {
    const auto m = mass_.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const auto velocity = state.velocity.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (std::size_t i = 0; i < owned.size(); ++i) {
      m(3 * i, 0) = m(3 * i + 1, 0) = lattice.mass[owned[i]];
      m(3 * i + 2, 0) = lattice.rotaryInertia[owned[i]];
      for (int k = 0; k < 3; ++k)
        velocity(3 * i + k, 0) = 0.0;
    }
    for (const auto& initial : run.conditions.initialVelocities)
      for (std::size_t i = 0; i < owned.size(); ++i)
        if (std::binary_search(initial.nodes.begin(), initial.nodes.end(), owned[i]))
          for (int k = 0; k < 3; ++k)
            velocity(3 * i + k, 0) = initial.velocity[k];
  }
  inverseMass_.reciprocal(mass_);
  // K0 is needed by stiffness damping only (the critical step comes from the links).
  if (rayleighStiffness_ != 0.0) {
    initialStiffness_ = run.system.createMatrix();
    Vector zero(run.system.ownedMap()), force(run.system.ownedMap());
    run.system.internalForceAndTangent(zero, force, *initialStiffness_);
  }
  state.energy.kinetic = kineticEnergy(state.velocity);
  // Each scheme takes a_0 from the equation of motion at every dof: no reaction at t = 0.
  state.supportRows = ownedConditions_.constrainedRows();
  state.supportReaction.assign(state.supportRows.size(), 0.0);
}

void Dynamics::externalForce(double t, Vector& force) const {
  force.putScalar(0.0);
  const auto view = force.getLocalViewHost(Tpetra::Access::ReadWrite);
  ownedConditions_.addExternalForces(t, view.data());
}

void Dynamics::prescribedRowValues(double t, std::vector<double>& values) const {
  ownedConditions_.prescribedValues(t, values);
}

void Dynamics::prescribedValues(double t, Vector& values) const {
  values.putScalar(0.0);
  ownedConditions_.setPrescribedValues(t,
                                       values.getLocalViewHost(Tpetra::Access::ReadWrite).data());
}

void Dynamics::predict(double dt, const Vector& prescribed, Vector& x) const {
  x.update(1.0, state_.displacement, dt, state_.velocity, 0.0);
  const auto xv = x.getLocalViewHost(Tpetra::Access::ReadWrite);
  const auto pv = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (int row : constrainedRows())
    xv(row, 0) = pv(row, 0);
}

bool Dynamics::breakLinksAndRefresh(const Vector& x, double t) {
  auto& fracture = run_.fracture;
  if (fracture.breakLinks(x, t, fracture.maxBreaksPerSolve(), false) == 0)
    return false;
  // The cells of broken links may touch: their contact energy at d replaces part of the links'.
  EnergyTerms& energy = state_.energy;
  const double withLinks = energy.stored + run_.system.contactEnergy();
  energy.stored = run_.system.internalForce(state_.displacement, state_.internalForce);
  run_.system.commitContact();
  fracture.addEnergy(withLinks - energy.stored - run_.system.contactEnergy());
  return true;
}

double Dynamics::kineticEnergy(const Vector& velocity) const {
  Vector momentum(velocity.getMap());
  momentum.elementWiseMultiply(1.0, mass_, velocity, 0.0);
  return 0.5 * momentum.dot(velocity);
}

void Dynamics::dampingForce(const Vector& velocity, Vector& force) const {
  force.putScalar(0.0);
  if (rayleighStiffness_ != 0.0)
    initialStiffness_->apply(velocity, force, Teuchos::NO_TRANS, rayleighStiffness_, 0.0);
  if (rayleighMass_ != 0.0)
    force.elementWiseMultiply(rayleighMass_, mass_, velocity, 1.0);
  // Constrained dofs move as prescribed: no damping force there.
  const auto view = force.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (int row : constrainedRows())
    view(row, 0) = 0.0;
}

double Dynamics::criticalTimeStep() const {
  const double bound = run_.system.initialStiffnessGershgorinBound();
  return bound > 0.0 ? 2.0 / std::sqrt(bound) : 1.0e300;
}

int Dynamics::stepsFor(double finalTime, double dt) {
  checkStepCount(finalTime / dt, "fracsim/Time Integrator");
  return std::max(1, static_cast<int>(std::ceil(finalTime / dt - 1e-9)));
}

} // namespace fracsim
