#include "newmark_family.hpp"

#include "fracsim/io/checkpoint.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/time/time_settings.hpp"

#include <ostream>

namespace fracsim {

/// The residual of one Newmark-family step as a function of d_{n+1}.
class NewmarkStep : public NonlinearProblem {
public:
  NewmarkStep(const Dynamics& dynamics, const MotionState& state, const LinkSystem& system,
              const NewmarkCoefficients& k, double dt)
      : dynamics_(dynamics), state_(state), system_(system), k_(k), dt_(dt),
        map_(system.ownedMap()), a1_(map_), v1_(map_), damping_(map_), massDiagonal_(map_),
        previousTerms_(map_), load_(map_) {
    massDiagonal_.update(1.0 / (k.beta * dt * dt), dynamics.mass(), 0.0);
    if (dynamics.rayleighMass() != 0.0)
      massDiagonal_.update((1.0 + k.alpha) * k.gamma / (k.beta * dt) * dynamics.rayleighMass(),
                           dynamics.mass(), 1.0);
  }

  /// Fixes the data of step n -> n+1: F_n, C v_n, P_n, P_{n+1}.
  void prepare(const Vector& internalNow, const Vector& dampingNow, const Vector& loadNow,
               const Vector& loadNext) {
    // -alpha (F_n + C v_n) - (1 + alpha) P_{n+1} + alpha P_n
    previousTerms_.update(-k_.alpha, internalNow, -k_.alpha, dampingNow, 0.0);
    previousTerms_.update(-(1.0 + k_.alpha), loadNext, k_.alpha, loadNow, 1.0);
    load_.update(1.0, loadNext, 0.0);
  }

  /// a_{n+1} and v_{n+1} from d_{n+1} by Newmark's updates.
  void kinematics(const Vector& x, Vector& a1, Vector& v1) const {
    const double b = k_.beta, g = k_.gamma, dt = dt_;
    a1.update(1.0 / (b * dt * dt), x, -1.0 / (b * dt * dt), state_.displacement, 0.0);
    a1.update(-1.0 / (b * dt), state_.velocity, -(0.5 - b) / b, state_.acceleration, 1.0);
    v1.update(1.0, state_.velocity, dt * (1.0 - g), state_.acceleration, 0.0);
    v1.update(dt * g, a1, 1.0);
  }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override {
    kinematics(x, a1_, v1_);
    if (jacobian) {
      system_.internalForceAndTangent(x, residual, *jacobian);
    } else {
      system_.internalForce(x, residual);
    }
    dynamics_.dampingForce(v1_, damping_);
    // r = M a1 + (1 + alpha)(F + C v1) + previous terms
    residual.update(1.0, damping_, 1.0);
    residual.scale(1.0 + k_.alpha);
    residual.elementWiseMultiply(1.0, dynamics_.mass(), a1_, 1.0);
    residual.update(1.0, previousTerms_, 1.0);
    if (jacobian) {
      // (1 + alpha) K_T is in place; add M / (beta dt^2) (+ the mass damping), and the
      // stiffness damping (1 + alpha) gamma / (beta dt) a1 K0, then scale K_T by (1 + alpha).
      if (k_.alpha != 0.0) {
        jacobian->resumeFill();
        jacobian->scale(1.0 + k_.alpha);
        jacobian->fillComplete();
      }
      const double stiffnessDamping =
          (1.0 + k_.alpha) * k_.gamma / (k_.beta * dt_) * dynamics_.rayleighStiffness();
      system_.addToTangent(*jacobian, massDiagonal_, stiffnessDamping,
                           dynamics_.initialStiffness());
    }
  }

private:
  const Dynamics& dynamics_;
  const MotionState& state_;
  const LinkSystem& system_;
  NewmarkCoefficients k_;
  double dt_;
  Teuchos::RCP<const Map> map_;
  Vector a1_, v1_, damping_, massDiagonal_, previousTerms_, load_;
};

NewmarkFamily::NewmarkFamily(std::string name) : name_(std::move(name)) {}

NewmarkFamily::~NewmarkFamily() = default;

StepperTraits NewmarkFamily::traits() const {
  StepperTraits traits;
  traits.name = name_;
  traits.summary = "implicit";
  traits.cutsSteps = true;
  return traits;
}

StepPlan NewmarkFamily::initialize(RunContext& run, MotionState& state) {
  run_ = &run;
  state_ = &state;
  dynamics_ = std::make_unique<Dynamics>(run, state);
  const int steps = Dynamics::stepsFor(run.time.finalTime, run.time.timeStep);
  dt_ = run.time.finalTime / steps;
  solver_ = std::make_unique<NonlinearSolver>(run.system, run.time.solver, Jacobian::MassDominated,
                                              dynamics_->constrained());
  const auto& map = run.system.ownedMap();
  for (auto* vector : {&damping_, &load_, &nextLoad_, &prescribed_, &x_, &nextAcceleration_,
                       &nextVelocity_, &nextInternal_, &nextDamping_, &increment_, &mean_})
    *vector = std::make_unique<Vector>(map);
  nominal_ = std::make_unique<NewmarkStep>(*dynamics_, state, run.system, coefficients_, dt_);
  const NewmarkCoefficients& k = coefficients_;
  if (run.system.comm()->getRank() == 0 && !run.repartitioned)
    run.log << "fracsim: " << name_ << " (alpha " << k.alpha << ", beta " << k.beta << ", gamma "
            << k.gamma << "), " << steps << " steps of " << dt_ << " s\n";
  return {steps, dt_};
}

void NewmarkFamily::save(Checkpoint& checkpoint) const {
  checkpoint.velocity = run_->system.gatherGlobal(state_->velocity);
  checkpoint.acceleration = run_->system.gatherGlobal(state_->acceleration);
}

void NewmarkFamily::restore(const Checkpoint& checkpoint) {
  run_->system.scatterOwned(requiredState(checkpoint, checkpoint.velocity, "velocity"),
                            state_->velocity);
  run_->system.scatterOwned(requiredState(checkpoint, checkpoint.acceleration, "acceleration"),
                            state_->acceleration);
}

/// The forces at t_n follow from d_n and v_n; at t = 0 also a_0 = M^-1 (P_0 - F_0 - C v_0).
void NewmarkFamily::start(int first) {
  MotionState& state = *state_;
  state.energy.stored = run_->system.internalForce(state.displacement, state.internalForce);
  run_->system.commitContact();
  dynamics_->dampingForce(state.velocity, *damping_);
  // t_n as the step that reached it computed it, so that a restart goes on bit for bit.
  dynamics_->externalForce(first > 0 ? (first - 1) * dt_ + dt_ : 0.0, *load_);
  state.energy.kinetic = dynamics_->kineticEnergy(state.velocity);
  if (first == 0) {
    state.acceleration.update(1.0, *load_, -1.0, state.internalForce, 0.0);
    state.acceleration.update(-1.0, *damping_, 1.0);
    state.acceleration.elementWiseMultiply(1.0, dynamics_->inverseMass(), state.acceleration, 0.0);
  }
}

bool NewmarkFamily::takeStep(int /*step*/, double t, double h, bool /*fieldStep*/) {
  MotionState& state = *state_;
  LinkSystem& system = run_->system;
  const Dynamics& dynamics = *dynamics_;
  Vector &internal = state.internalForce, &damping = *damping_, &load = *load_,
         &nextLoad = *nextLoad_, &prescribed = *prescribed_, &x = *x_, &a1 = *nextAcceleration_,
         &v1 = *nextVelocity_, &nextInternal = *nextInternal_, &nextDamping = *nextDamping_,
         &increment = *increment_, &mean = *mean_;
  const double next = t + h;
  if (h != dt_)
    cut_ = std::make_unique<NewmarkStep>(dynamics, state, system, coefficients_, h);
  NewmarkStep& step = h == dt_ ? *nominal_ : *cut_;
  dynamics.externalForce(next, nextLoad);
  dynamics.prescribedValues(next, prescribed);
  step.prepare(internal, damping, load, nextLoad);
  dynamics.predict(h, prescribed, x);
  SolveReport report = solver_->solve(step, x, prescribed);
  // Break the most critical links and solve the step again, until none violates; the
  // start-of-step forces then lose the broken links too.
  while (report.converged && dynamics_->breakLinksAndRefresh(x, next)) {
    step.prepare(internal, damping, load, nextLoad);
    report = solver_->solve(step, x, prescribed);
  }
  totalIterations_ += report.iterations;
  if (!report.converged)
    return false;
  step.kinematics(x, a1, v1);
  const double storedBefore = state.energy.stored,
               kineticBefore = dynamics.kineticEnergy(state.velocity);
  state.energy.stored = system.internalForce(x, nextInternal);
  const double contactBefore = system.contactEnergy();
  system.commitContact();
  dynamics.dampingForce(v1, nextDamping);
  increment.update(1.0, x, -1.0, state.displacement, 0.0);
  // Trapezoidal power of the loads (and of the supports, whose reactions are the residual of
  // the free equations at constrained dofs) and of the damping.
  mean.update(0.5, load, 0.5, nextLoad, 0.0);
  const double external = mean.dot(increment);
  mean.update(0.5, damping, 0.5, nextDamping, 0.0);
  const double dissipated = mean.dot(increment);
  Vector reactionNow(system.ownedMap()), reactionNext(system.ownedMap());
  for (Vector* r : {&reactionNow, &reactionNext})
    r->putScalar(0.0);
  {
    // Reactions R = M a + F + C v - P at the constrained dofs, at t_n and t_{n+1}.
    const auto rn = reactionNow.getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto r1 = reactionNext.getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto m = dynamics.mass().getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto an = state.acceleration.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto a1v = a1.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto fn = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto f1 = nextInternal.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto pn = load.getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto p1 = nextLoad.getLocalViewHost(Tpetra::Access::ReadOnly);
    // The reaction at t_{n+1} goes to the sensors too (C v is 0 at prescribed dofs: Dynamics).
    const auto& rows = dynamics.constrainedRows();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int row = rows[i];
      rn(row, 0) = m(row, 0) * an(row, 0) + fn(row, 0) - pn(row, 0);
      r1(row, 0) = m(row, 0) * a1v(row, 0) + f1(row, 0) - p1(row, 0);
      state.supportReaction[i] = r1(row, 0);
    }
  }
  mean.update(0.5, reactionNow, 0.5, reactionNext, 0.0);
  const double supports = mean.dot(increment);
  state.displacement.update(1.0, x, 0.0);
  state.velocity.update(1.0, v1, 0.0);
  state.acceleration.update(1.0, a1, 0.0);
  internal.update(1.0, nextInternal, 0.0);
  damping.update(1.0, nextDamping, 0.0);
  load.update(1.0, nextLoad, 0.0);
  EnergyTerms& energy = state.energy;
  energy.kinetic = dynamics.kineticEnergy(state.velocity);
  energy.externalWork += external + supports;
  energy.damping += dissipated;
  // What the scheme itself adds or removes, from its discrete energy identity.
  energy.numerical += external + supports - dissipated - (energy.kinetic - kineticBefore) -
                      (energy.stored - storedBefore) - (system.contactEnergy() - contactBefore);
  return true;
}

void NewmarkFamily::finish(std::ostream& log, int steps, int cutSteps) const {
  log << "fracsim: " << name_ << ": " << totalIterations_ << " Newton iterations in " << steps
      << " steps" << (cutSteps ? ", " + std::to_string(cutSteps) + " of them cut" : "") << "\n";
}

} // namespace fracsim
