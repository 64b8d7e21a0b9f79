// Time Integrator/Type = Energy Decaying (MODEL.md section 5, after Ibrahimbegovic & Mamouri
// 2002), written at mid-step:
//   M (v_{n+1} - v_n) / dt + C v_{n+1/2} + F_alg = F_ext(t_{n+1/2}),
//   d_{n+1} = d_n + dt/2 (v_{n+1} + v_n) + alpha2 dt (v_{n+1} - v_n),
// solved by Newton on d_{n+1} (v_{n+1} follows from the second line). F_alg is the
// stress-averaged force (energy decays for the nonlinear beams) or, with Internal Force = Force
// Averaged, the paper's (F_{n+1} + F_n)/2 + alpha1 (F_{n+1} - F_n). Without damping and loads,
//   KE_{n+1} + W_{n+1} - KE_n - W_n = -alpha2 dv' M dv - alpha1 l deps' D deps,
// which is what the numerical column books (for Force Averaged: the alpha2 term plus what the
// force average fails to account for, F_alg . dd - dW).

#include "fracsim/app/simulation.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/io/progress.hpp"
#include "fracsim/registry.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/time/dynamic_state.hpp"
#include "fracsim/time/fracture_state.hpp"

#include <optional>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// The residual of one energy-decaying step as a function of d_{n+1}.
class EnergyDecayingStep : public NonlinearProblem {
public:
  EnergyDecayingStep(const DynamicState& state, double dt, double alpha1, double alpha2,
                     bool stressAveraged)
      : s_(state), dt_(dt), alpha1_(alpha1), alpha2_(alpha2), stressAveraged_(stressAveraged),
        map_(state.context.system.ownedMap()), dv_(map_), vMid_(map_), damping_(map_),
        internalOld_(map_), load_(map_), massDiagonal_(map_) {
    const double c = 1.0 / (dt * (0.5 + alpha2));
    massDiagonal_.update(c / dt, s_.mass, 0.0);
    if (s_.rayleighMass != 0.0)
      massDiagonal_.update(0.5 * c * s_.rayleighMass, s_.mass, 1.0);
  }

  /// Fixes the data of the step: F_ext at mid-step and, for Force Averaged, F_int(d_n).
  void prepare(const Vector& loadMid, const Vector& internalNow) {
    load_.update(1.0, loadMid, 0.0);
    internalOld_.update(1.0, internalNow, 0.0);
  }

  /// v_{n+1} - v_n from d_{n+1}.
  void velocityJump(const Vector& x, Vector& dv) const {
    const double c = 1.0 / (dt_ * (0.5 + alpha2_));
    dv.update(c, x, -c, s_.d, 0.0);
    dv.update(-c * dt_, s_.v, 1.0);
  }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override {
    const auto& system = s_.context.system;
    velocityJump(x, dv_);
    if (stressAveraged_) {
      system.stressAveragedForce(s_.d, x, alpha1_, residual, jacobian);
    } else {
      // (1/2 + alpha1) F(d_{n+1}) + (1/2 - alpha1) F(d_n)
      if (jacobian)
        system.internalForceAndTangent(x, residual, *jacobian);
      else
        system.internalForce(x, residual);
      residual.update(0.5 - alpha1_, internalOld_, 0.5 + alpha1_);
      if (jacobian) {
        jacobian->resumeFill();
        jacobian->scale(0.5 + alpha1_);
        jacobian->fillComplete();
      }
    }
    vMid_.update(1.0, s_.v, 0.5, dv_, 0.0);
    s_.dampingForce(vMid_, damping_);
    residual.update(1.0, damping_, -1.0, load_, 1.0);
    residual.elementWiseMultiply(1.0 / dt_, s_.mass, dv_, 1.0);
    if (jacobian) {
      const double c = 1.0 / (dt_ * (0.5 + alpha2_));
      system.addToTangent(*jacobian, massDiagonal_, 0.5 * c * s_.rayleighStiffness,
                          s_.initialStiffness.get());
    }
  }

private:
  const DynamicState& s_;
  double dt_, alpha1_, alpha2_;
  bool stressAveraged_;
  Teuchos::RCP<const Map> map_;
  Vector dv_, vMid_, damping_, internalOld_, load_, massDiagonal_;
};

/// The energy-decaying implicit scheme.
class EnergyDecaying : public Integrator {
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
    return list;
  }

  void run(IntegratorContext& c) override {
    DynamicState s(c);
    const Model& model = c.model;
    const auto& parameters = model.deck.sublist("Time Integrator");
    const auto& list = parameters.sublist("Energy Decaying");
    const double alpha1 = list.get<double>("alpha1"), alpha2 = list.get<double>("alpha2");
    const bool stressAveraged = list.get<std::string>("Internal Force") == "Stress Averaged";
    const bool root = c.system.comm()->getRank() == 0;
    const int steps = DynamicState::stepsFor(model.time.finalTime, model.time.timeStep);
    const double dt = model.time.finalTime / steps;
    NonlinearSolver solver(c.system, parameters, s.constrained);
    const auto& map = c.system.ownedMap();
    Vector internal(map), loadMid(map), prescribed(map), x(map), dv(map), increment(map),
        damping(map), vMid(map), falg(map);
    // A restart takes d_n, v_n and the links and contact of its step.
    int first = 0;
    if (c.restart) {
      const Checkpoint& k = *c.restart;
      first = s.restoreShared(k, dt, steps);
      c.system.scatterOwned(requiredState(k, k.velocity, "velocity"), s.v);
    }
    s.energy.stored = c.system.internalForce(s.d, internal);
    c.system.commitContact();
    s.energy.kinetic = s.kineticEnergy(s.v);
    if (!c.restart)
      s.write(0, steps, 0.0, internal);
    auto addState = [&](Checkpoint& k) { k.velocity = c.system.gatherGlobal(s.v); };
    if (root)
      c.log << "fracsim: energy decaying (" << list.get<std::string>("Internal Force")
            << ", alpha1 " << alpha1 << ", alpha2 " << alpha2 << "), " << steps << " steps of "
            << dt << " s\n";

    EnergyDecayingStep nominal(s, dt, alpha1, alpha2, stressAveraged);
    std::optional<EnergyDecayingStep> cut; // the residual of a cut step, of its own length
    long totalIterations = 0;
    // One step [t, t + h]: false, with the state unchanged, when Newton does not converge.
    auto advance = [&](double t, double h) -> bool {
      const double next = t + h;
      if (h != dt)
        cut.emplace(s, h, alpha1, alpha2, stressAveraged);
      EnergyDecayingStep& step = h == dt ? nominal : *cut;
      s.externalForce(next - 0.5 * h, loadMid);
      s.prescribedValues(next, prescribed);
      step.prepare(loadMid, internal);
      s.predict(h, prescribed, x);
      SolveReport report = solver.solve(step, x, prescribed);
      // Break the most critical links and solve the step again, until none violates.
      while (report.converged && s.breakLinksAndRefresh(x, next, internal)) {
        step.prepare(loadMid, internal);
        report = solver.solve(step, x, prescribed);
      }
      totalIterations += report.iterations;
      if (!report.converged)
        return false;
      step.velocityJump(x, dv);
      increment.update(1.0, x, -1.0, s.d, 0.0);
      const double storedBefore = s.energy.stored;
      // Booked before the state moves on: F_ext(t_{n+1/2}) and C v_{n+1/2} times the increment.
      vMid.update(1.0, s.v, 0.5, dv, 0.0);
      s.dampingForce(vMid, damping);
      s.energy.externalWork += loadMid.dot(increment);
      s.energy.damping += damping.dot(increment);
      Vector momentum(map);
      momentum.elementWiseMultiply(1.0, s.mass, dv, 0.0);
      double numerical = alpha2 * momentum.dot(dv);
      const double contactBefore = c.system.contactEnergy();
      if (stressAveraged) {
        numerical += c.system.stressAveragedDissipation(s.d, x, alpha1);
        // Contact enters at the end point: its work minus its energy change.
        c.system.contactForce(x, falg);
        numerical += falg.dot(increment);
      } else {
        Vector internalNext(map);
        c.system.internalForce(x, internalNext);
        falg.update(0.5 + alpha1, internalNext, 0.5 - alpha1, internal, 0.0);
        numerical += falg.dot(increment) - (c.system.internalForce(x, internalNext) - storedBefore);
      }
      c.system.commitContact();
      numerical -= c.system.contactEnergy() - contactBefore;
      s.energy.numerical += numerical;
      s.d.update(1.0, x, 0.0);
      s.v.update(1.0, dv, 1.0);
      s.energy.stored = c.system.internalForce(s.d, internal);
      s.energy.kinetic = s.kineticEnergy(s.v);
      return true;
    };

    c.progress.start(steps, steps * dt);
    for (int n = first; n < steps; ++n) {
      const double next = (n + 1) * dt;
      s.advanceCutting("Energy Decaying", n + 1, steps, n * dt, dt, advance, internal);
      s.write(n + 1, steps, next, internal);
      s.checkpointOrStop(n + 1, steps, next, dt, internal, addState);
      c.progress.step(n + 1, next);
    }
    c.progress.finish();
    if (root)
      c.log << "fracsim: energy decaying: " << totalIterations << " Newton iterations in " << steps
            << " steps" << (s.cutSteps ? ", " + std::to_string(s.cutSteps) + " of them cut" : "")
            << "\n";
  }
};

const Registrar<Integrator, EnergyDecaying> registrar("Energy Decaying");

} // namespace

} // namespace fracsim
