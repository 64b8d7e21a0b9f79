// Time Integrator/Type = Energy Decaying (docs/model.md, "Energy Decaying";
// after Ibrahimbegovic & Mamouri 2002), written at mid-step:
//   M (v_{n+1} - v_n) / dt + C v_{n+1/2} + F_alg = F_ext(t_{n+1/2}),
//   d_{n+1} = d_n + dt/2 (v_{n+1} + v_n) + alpha2 dt (v_{n+1} - v_n),
// solved by Newton on d_{n+1} (v_{n+1} follows from the second line). F_alg is the
// stress-averaged force (energy decays for the nonlinear beams) or, with Internal Force = Force
// Averaged, the paper's (F_{n+1} + F_n)/2 + alpha1 (F_{n+1} - F_n). Without damping and loads,
//   KE_{n+1} + W_{n+1} - KE_n - W_n = -alpha2 dv' M dv - alpha1 l deps' D deps,
// which is what the numerical column books (for Force Averaged: the alpha2 term plus what the
// force average fails to account for, F_alg . dd - dW).
//
// Order = 2 (docs/model.md, "Second-order energy decay") takes each step as two such sub-steps
// a and b of dt/2 with alpha1 = alpha2 = kappa/4, the second one adding the first one's
// increments with the weight c = -kappa/2:
//   d_b - d_a = ... + c (dt/2) dv_a,   S_alg,b = ... + c D deps_a,
// so that the step dissipates (kappa/4) (|dv_a - dv_b|_M^2 + sum l |deps_a - deps_b|_D^2) >= 0,
// which vanishes to O(dt^4) for smooth motion: second order, spectral radius rho_inf at
// omega dt -> infinity for kappa = 2 (sqrt 2 - sqrt(1 + rho_inf)) / (sqrt 2 + sqrt(1 + rho_inf)).

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/parallel/contact_system.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/time/dynamics.hpp"
#include "fracsim/time/stepper.hpp"
#include "fracsim/time/time_settings.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <ostream>
#include <vector>

namespace fracsim {

namespace {

/// The residual of one energy-decaying step as a function of d_{n+1}.
class EnergyDecayingStep : public NonlinearProblem {
public:
  EnergyDecayingStep(const Dynamics& dynamics, const MotionState& state, const LinkSystem& system,
                     double dt, double alpha1, double alpha2, bool stressAveraged)
      : dynamics_(dynamics), state_(state), system_(system), dt_(dt), alpha1_(alpha1),
        alpha2_(alpha2), stressAveraged_(stressAveraged), map_(system.ownedMap()), dv_(map_),
        vMid_(map_), damping_(map_), internalOld_(map_), load_(map_), massDiagonal_(map_) {
    const double c = 1.0 / (dt * (0.5 + alpha2));
    massDiagonal_.update(c / dt, dynamics.mass(), 0.0);
    if (dynamics.rayleighMass() != 0.0)
      massDiagonal_.update(0.5 * c * dynamics.rayleighMass(), dynamics.mass(), 1.0);
  }

  /// Fixes the data of the step: F_ext at mid-step and, for Force Averaged, F_int(d_n).
  void prepare(const Vector& loadMid, const Vector& internalNow) {
    load_.update(1.0, loadMid, 0.0);
    internalOld_.update(1.0, internalNow, 0.0);
  }

  /// The sub-step before, for the second sub-step of Order 2: its start displacement and its
  /// velocity jump, added with `weight` to the update of d and (as strains) to the stress
  /// average; null pointers for a step of its own.
  void setEarlier(const Vector* displacement, const Vector* jump, double weight) {
    earlierDisplacement_ = displacement;
    earlierJump_ = jump;
    earlierWeight_ = weight;
  }

  /// v_{n+1} - v_n from d_{n+1}.
  void velocityJump(const Vector& x, Vector& dv) const {
    const double c = 1.0 / (dt_ * (0.5 + alpha2_));
    dv.update(c, x, -c, state_.displacement, 0.0);
    dv.update(-c * dt_, state_.velocity, 1.0);
    // d_{n+1} - d_n = ... + weight dt dv_earlier: a constant, so the Jacobian is unchanged.
    if (earlierJump_ != nullptr)
      dv.update(-c * dt_ * earlierWeight_, *earlierJump_, 1.0);
  }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override {
    velocityJump(x, dv_);
    if (stressAveraged_) {
      system_.stressAveragedForce(state_.displacement, x, alpha1_, residual, jacobian,
                                  earlierDisplacement_, earlierWeight_);
    } else {
      // (1/2 + alpha1) F(d_{n+1}) + (1/2 - alpha1) F(d_n)
      if (jacobian)
        system_.internalForceAndTangent(x, residual, *jacobian);
      else
        system_.internalForce(x, residual);
      residual.update(0.5 - alpha1_, internalOld_, 0.5 + alpha1_);
      if (jacobian) {
        jacobian->resumeFill();
        jacobian->scale(0.5 + alpha1_);
        jacobian->fillComplete();
      }
    }
    vMid_.update(1.0, state_.velocity, 0.5, dv_, 0.0);
    dynamics_.dampingForce(vMid_, damping_);
    residual.update(1.0, damping_, -1.0, load_, 1.0);
    residual.elementWiseMultiply(1.0 / dt_, dynamics_.mass(), dv_, 1.0);
    if (jacobian) {
      const double c = 1.0 / (dt_ * (0.5 + alpha2_));
      system_.addToTangent(*jacobian, massDiagonal_, 0.5 * c * dynamics_.rayleighStiffness(),
                           dynamics_.initialStiffness());
    }
  }

private:
  const Dynamics& dynamics_;
  const MotionState& state_;
  const LinkSystem& system_;
  double dt_, alpha1_, alpha2_;
  bool stressAveraged_;
  Teuchos::RCP<const Map> map_;
  Vector dv_, vMid_, damping_, internalOld_, load_, massDiagonal_;
  const Vector* earlierDisplacement_ = nullptr; ///< see setEarlier()
  const Vector* earlierJump_ = nullptr;
  double earlierWeight_ = 0.0;
};

/// kappa of Order 2 for the spectral radius rho_inf at omega dt -> infinity: the root in
/// [0, 2 (sqrt 2 - 1) / (sqrt 2 + 1)] of rho_inf = (1 - 3 kappa + kappa^2 / 4) / (1 + kappa / 2)^2
/// (docs/model.md, "Second-order energy decay"), written without cancellation at rho_inf = 1.
double kappaForSpectralRadius(double rhoInf) {
  const double a = std::sqrt(2.0), b = std::sqrt(1.0 + rhoInf);
  return 2.0 * (a - b) / (a + b);
}

/// The energy-decaying implicit scheme.
class EnergyDecaying : public Stepper {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Energy Decaying");
    declareDouble(list, "alpha1", 0.05, "Dissipation of the stress (or force) average [-]",
                  nonNegative());
    declareDouble(list, "alpha2", 0.05, "Dissipation of the displacement update [-]",
                  nonNegative());
    declareChoice(list, "Internal Force", "Stress Averaged", {"Stress Averaged", "Force Averaged"},
                  "Stress Averaged: energy decays for nonlinear beams; Force Averaged: the paper's "
                  "literal variant, for comparison");
    declareInt(list, "Order", 1,
               "1: the paper's first-order scheme (alpha1, alpha2); 2: second-order accurate, "
               "two sub-steps per step, dissipation set by Spectral Radius (alpha1, alpha2 unused)",
               closed(1, 2));
    declareDouble(list, "Spectral Radius", 0.5,
                  "Order 2: spectral radius rho_inf at omega dt -> infinity (1 dissipates nothing, "
                  "0 damps the highest frequencies most) [-]",
                  closed(0.0, 1.0));
    return list;
  }

  void readSettings(const Teuchos::ParameterList& timeIntegrator) override {
    const auto& list = timeIntegrator.sublist("Energy Decaying");
    alpha1_ = list.get<double>("alpha1");
    alpha2_ = list.get<double>("alpha2");
    internalForceName_ = list.get<std::string>("Internal Force");
    stressAveraged_ = internalForceName_ == "Stress Averaged";
    order_ = list.get<int>("Order");
    spectralRadius_ = list.get<double>("Spectral Radius");
    if (order_ == 2 && !stressAveraged_)
      throw InputError("fracsim/Time Integrator/Energy Decaying/Internal Force: Order 2 needs "
                       "\"Stress Averaged\" (its energy decay rests on the stress average)");
    // The sub-steps' own dissipation and the weight of the first one's increments in the second.
    kappa_ = kappaForSpectralRadius(spectralRadius_);
  }

  StepperTraits traits() const override {
    StepperTraits traits;
    traits.name = "Energy Decaying";
    traits.summary = "implicit";
    traits.cutsSteps = true;
    return traits;
  }

  StepPlan initialize(RunContext& run, MotionState& state) override {
    run_ = &run;
    state_ = &state;
    dynamics_ = std::make_unique<Dynamics>(run, state);
    const int steps = Dynamics::stepsFor(run.time.finalTime, run.time.timeStep);
    dt_ = run.time.finalTime / steps;
    solver_ = std::make_unique<NonlinearSolver>(run.system, run.time.solver,
                                                Jacobian::MassDominated, dynamics_->constrained());
    const auto& map = run.system.ownedMap();
    for (auto* vector :
         {&loadMid_, &prescribed_, &x_, &dv_, &increment_, &damping_, &vMid_, &algorithmicForce_})
      *vector = std::make_unique<Vector>(map);
    if (order_ == 1) {
      nominal_ = std::make_unique<EnergyDecayingStep>(*dynamics_, state, run.system, dt_, alpha1_,
                                                      alpha2_, stressAveraged_);
    } else {
      for (auto* vector : {&earlierDisplacement_, &earlierVelocity_, &earlierJump_})
        *vector = std::make_unique<Vector>(map);
      nominal_ = makeSubStep(0.5 * dt_, false);
      nominalSecond_ = makeSubStep(0.5 * dt_, true);
    }
    if (run.system.comm()->getRank() == 0 && !run.repartitioned) {
      if (order_ == 1)
        run.log << "fracsim: energy decaying (" << internalForceName_ << ", alpha1 " << alpha1_
                << ", alpha2 " << alpha2_ << "), " << steps << " steps of " << dt_ << " s\n";
      else
        run.log << "fracsim: energy decaying (order 2, spectral radius " << spectralRadius_
                << ": two sub-steps, kappa " << kappa_ << "), " << steps << " steps of " << dt_
                << " s\n";
    }
    return {steps, dt_};
  }

  void save(Checkpoint& checkpoint) const override {
    checkpoint.velocity = run_->system.gatherGlobal(state_->velocity);
  }

  void restore(const Checkpoint& checkpoint) override {
    run_->system.scatterOwned(requiredState(checkpoint, checkpoint.velocity, "velocity"),
                              state_->velocity);
  }

  /// The forces at t_n follow from d_n.
  void start(int /*first*/) override {
    MotionState& state = *state_;
    state.energy.stored = run_->system.internalForce(state.displacement, state.internalForce);
    run_->system.commitContact();
    state.energy.kinetic = dynamics_->kineticEnergy(state.velocity);
  }

  bool takeStep(int /*step*/, double t, double h, bool /*fieldStep*/) override {
    if (order_ == 1) {
      if (h != dt_)
        cut_ = std::make_unique<EnergyDecayingStep>(*dynamics_, *state_, run_->system, h, alpha1_,
                                                    alpha2_, stressAveraged_);
      return advance(h == dt_ ? *nominal_ : *cut_, t, h, alpha1_, alpha2_, nullptr, 0.0);
    }
    return takeSecondOrderStep(t, h);
  }

  double stepTime(int step) const override { return step * dt_; }

  long newtonIterations() const override { return totalIterations_; }
  void addEarlierIterations(long iterations) override { totalIterations_ += iterations; }

  void finish(std::ostream& log, int steps, int cutSteps) const override {
    log << "fracsim: energy decaying: " << totalIterations_ << " Newton iterations in " << steps
        << " steps" << (cutSteps ? ", " + std::to_string(cutSteps) + " of them cut" : "")
        << (order_ == 2 ? " (two sub-steps each)" : "") << "\n";
  }

private:
  /// A sub-step of Order 2 of length h: the first (alpha1 = alpha2 = kappa/4) or the second,
  /// which also reads the first one's start and velocity jump.
  std::unique_ptr<EnergyDecayingStep> makeSubStep(double h, bool second) {
    auto step = std::make_unique<EnergyDecayingStep>(*dynamics_, *state_, run_->system, h,
                                                     0.25 * kappa_, 0.25 * kappa_, true);
    if (second)
      step->setEarlier(earlierDisplacement_.get(), earlierJump_.get(), -0.5 * kappa_);
    return step;
  }

  /// One step of Order 2: two sub-steps of h/2, the state moving on after each. When the second
  /// does not converge, the state goes back to t (the contact's friction too) and the step
  /// fails as a whole, to be cut.
  bool takeSecondOrderStep(double t, double h) {
    MotionState& state = *state_;
    LinkSystem& system = run_->system;
    const double half = 0.5 * h;
    if (h != dt_) {
      cut_ = makeSubStep(half, false);
      cutSecond_ = makeSubStep(half, true);
    }
    EnergyDecayingStep& first = h == dt_ ? *nominal_ : *cut_;
    EnergyDecayingStep& second = h == dt_ ? *nominalSecond_ : *cutSecond_;
    earlierDisplacement_->update(1.0, state.displacement, 0.0);
    earlierVelocity_->update(1.0, state.velocity, 0.0);
    const EnergyTerms energyBefore = state.energy;
    const std::vector<double> reactionBefore = state.supportReaction;
    ContactSystem* contact = system.contact();
    std::vector<std::uint64_t> slipPairs;
    std::vector<double> slips;
    double contactPotential = 0.0, contactDissipated = 0.0;
    if (contact) {
      contact->committedSlips(slipPairs, slips);
      contactPotential = contact->committedPotential();
      contactDissipated = contact->dissipated();
    }
    const double quarter = 0.25 * kappa_;
    if (!advance(first, t, half, quarter, quarter, nullptr, 0.0))
      return false;
    earlierJump_->update(1.0, *dv_, 0.0);
    if (advance(second, t + half, half, quarter, quarter, earlierJump_.get(), -0.5 * kappa_))
      return true;
    // Back to t. Links the first sub-step broke stay broken, as after any failed solve; the
    // stored energy at t is then that of the links left (their energy went to fracture).
    state.displacement.update(1.0, *earlierDisplacement_, 0.0);
    state.velocity.update(1.0, *earlierVelocity_, 0.0);
    state.energy = energyBefore;
    state.supportReaction = reactionBefore;
    if (contact)
      contact->restore(slipPairs, slips, contactPotential, contactDissipated,
                       system.gatherGlobal(state.displacement));
    state.energy.stored = system.internalForce(state.displacement, state.internalForce);
    return false;
  }

  /// One step (Order 1) or sub-step (Order 2) of length h from t with the state's d and v at
  /// its start: solves it, breaking links and solving again, books its energies and moves the
  /// state on. `earlierJump` (the second sub-step of Order 2) enters the numerical dissipation
  /// with `earlierWeight`, as in the step's update of d.
  bool advance(EnergyDecayingStep& step, double t, double h, double alpha1, double alpha2,
               const Vector* earlierJump, double earlierWeight) {
    MotionState& state = *state_;
    LinkSystem& system = run_->system;
    const Dynamics& dynamics = *dynamics_;
    Vector &internal = state.internalForce, &loadMid = *loadMid_, &prescribed = *prescribed_,
           &x = *x_, &dv = *dv_, &increment = *increment_, &damping = *damping_, &vMid = *vMid_,
           &falg = *algorithmicForce_;
    const double next = t + h;
    dynamics.externalForce(next - 0.5 * h, loadMid);
    dynamics.prescribedValues(next, prescribed);
    step.prepare(loadMid, internal);
    dynamics.predict(h, prescribed, x);
    SolveReport report = solver_->solve(step, x, prescribed);
    // Break the most critical links and solve the step again, until none violates.
    while (report.converged && dynamics_->breakLinksAndRefresh(x, next)) {
      step.prepare(loadMid, internal);
      report = solver_->solve(step, x, prescribed);
    }
    totalIterations_ += report.iterations;
    if (!report.converged)
      return false;
    step.velocityJump(x, dv);
    increment.update(1.0, x, -1.0, state.displacement, 0.0);
    const double storedBefore = state.energy.stored;
    // Booked before the state moves on: F_ext(t_{n+1/2}) and C v_{n+1/2} times the increment.
    vMid.update(1.0, state.velocity, 0.5, dv, 0.0);
    dynamics.dampingForce(vMid, damping);
    state.energy.externalWork += loadMid.dot(increment);
    state.energy.damping += damping.dot(increment);
    Vector momentum(system.ownedMap());
    momentum.elementWiseMultiply(1.0, dynamics.mass(), dv, 0.0);
    double numerical = alpha2 * momentum.dot(dv);
    if (earlierJump != nullptr)
      numerical += earlierWeight * momentum.dot(*earlierJump);
    const double contactBefore = system.contactEnergy();
    if (stressAveraged_) {
      numerical += system.stressAveragedDissipation(
          state.displacement, x, alpha1, earlierJump ? earlierDisplacement_.get() : nullptr,
          earlierWeight);
      // Contact enters at the end point: its work minus its energy change.
      system.contactForce(x, falg);
      numerical += falg.dot(increment);
    } else {
      Vector internalNext(system.ownedMap());
      system.internalForce(x, internalNext);
      falg.update(0.5 + alpha1, internalNext, 0.5 - alpha1, internal, 0.0);
      numerical += falg.dot(increment) - (system.internalForce(x, internalNext) - storedBefore);
    }
    system.commitContact();
    numerical -= system.contactEnergy() - contactBefore;
    state.energy.numerical += numerical;
    state.displacement.update(1.0, x, 0.0);
    state.velocity.update(1.0, dv, 1.0);
    state.energy.stored = system.internalForce(state.displacement, internal);
    state.energy.kinetic = dynamics.kineticEnergy(state.velocity);
    setSupportReaction(next, h);
    return true;
  }

  /// The supports' reaction after a step of length h to t, for the sensors: R = M (v_{n+1} -
  /// v_n) / h + F_int(d_{n+1}) - F_ext(t) at the prescribed dofs (C v is 0 there: Dynamics).
  void setSupportReaction(double t, double h) {
    MotionState& state = *state_;
    const Dynamics& dynamics = *dynamics_;
    if (state.supportRows.empty())
      return;
    dynamics.loadedRowForces(t, loadedForces_);
    const auto m = dynamics.mass().getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto jump = dv_->getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto fi = state.internalForce.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t i = 0; i < state.supportRows.size(); ++i) {
      const int row = state.supportRows[i];
      const int slot = dynamics.loadedSlot(row);
      const double load = slot >= 0 ? loadedForces_[slot] : 0.0;
      state.supportReaction[i] = m(row, 0) * jump(row, 0) / h + fi(row, 0) - load;
    }
  }

  double alpha1_ = 0.0, alpha2_ = 0.0; ///< the deck's settings
  std::string internalForceName_;
  bool stressAveraged_ = true;
  int order_ = 1;
  double spectralRadius_ = 1.0; ///< rho_inf of Order 2
  double kappa_ = 0.0;          ///< Order 2's dissipation, from rho_inf
  RunContext* run_ = nullptr;
  MotionState* state_ = nullptr;
  std::unique_ptr<Dynamics> dynamics_;
  std::unique_ptr<NonlinearSolver> solver_;
  double dt_ = 0.0;
  /// The vectors of a step, made once.
  std::unique_ptr<Vector> loadMid_, prescribed_, x_, dv_, increment_, damping_, vMid_,
      algorithmicForce_;
  std::unique_ptr<EnergyDecayingStep> nominal_; ///< the residual of a whole step (Order 2: of
                                                ///< its first sub-step)
  std::unique_ptr<EnergyDecayingStep> cut_;     ///< the residual of a cut step, of its own length
  std::unique_ptr<EnergyDecayingStep> nominalSecond_, cutSecond_; ///< Order 2's second sub-steps
  /// Order 2: the state at the start of the step (for the second sub-step and for going back)
  /// and the first sub-step's velocity jump.
  std::unique_ptr<Vector> earlierDisplacement_, earlierVelocity_, earlierJump_;
  std::vector<double> loadedForces_; ///< F_ext at the loaded rows, for the reactions
  long totalIterations_ = 0;
};

const Registrar<Stepper, EnergyDecaying> registrar("Energy Decaying");

} // namespace

} // namespace fracsim
