#include "newmark_family.hpp"

#include "fracsim/app/simulation.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/progress.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/time/fracture_state.hpp"

#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// The residual of one Newmark-family step as a function of d_{n+1}.
class NewmarkStep : public NonlinearProblem {
public:
  NewmarkStep(const DynamicState& state, const NewmarkCoefficients& k, double dt)
      : s_(state), k_(k), dt_(dt), map_(state.context.system.ownedMap()), a1_(map_), v1_(map_),
        damping_(map_), massDiagonal_(map_), previousTerms_(map_), load_(map_) {
    massDiagonal_.update(1.0 / (k.beta * dt * dt), s_.mass, 0.0);
    if (s_.rayleighMass != 0.0)
      massDiagonal_.update((1.0 + k.alpha) * k.gamma / (k.beta * dt) * s_.rayleighMass, s_.mass,
                           1.0);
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
    a1.update(1.0 / (b * dt * dt), x, -1.0 / (b * dt * dt), s_.d, 0.0);
    a1.update(-1.0 / (b * dt), s_.v, -(0.5 - b) / b, s_.a, 1.0);
    v1.update(1.0, s_.v, dt * (1.0 - g), s_.a, 0.0);
    v1.update(dt * g, a1, 1.0);
  }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override {
    const auto& system = s_.context.system;
    kinematics(x, a1_, v1_);
    if (jacobian) {
      system.internalForceAndTangent(x, residual, *jacobian);
    } else {
      system.internalForce(x, residual);
    }
    s_.dampingForce(v1_, damping_);
    // r = M a1 + (1 + alpha)(F + C v1) + previous terms
    residual.update(1.0, damping_, 1.0);
    residual.scale(1.0 + k_.alpha);
    residual.elementWiseMultiply(1.0, s_.mass, a1_, 1.0);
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
          (1.0 + k_.alpha) * k_.gamma / (k_.beta * dt_) * s_.rayleighStiffness;
      system.addToTangent(*jacobian, massDiagonal_, stiffnessDamping, s_.initialStiffness.get());
    }
  }

private:
  const DynamicState& s_;
  NewmarkCoefficients k_;
  double dt_;
  Teuchos::RCP<const Map> map_;
  Vector a1_, v1_, damping_, massDiagonal_, previousTerms_, load_;
};

} // namespace

void runNewmarkFamily(IntegratorContext& c, const NewmarkCoefficients& k,
                      const std::string& scheme) {
  DynamicState s(c);
  const Model& model = c.model;
  const auto& parameters = model.deck.sublist("Time Integrator");
  const bool root = c.system.comm()->getRank() == 0;
  const int steps = DynamicState::stepsFor(model.time.finalTime, model.time.timeStep);
  const double dt = model.time.finalTime / steps;
  NonlinearSolver solver(c.system, parameters, s.constrained);
  const auto& map = c.system.ownedMap();
  Vector internal(map), damping(map), load(map), nextLoad(map), prescribed(map), x(map), a1(map),
      v1(map), nextInternal(map), nextDamping(map), increment(map), mean(map);

  // A restart takes d_n, v_n, a_n and the links and contact of its step; the forces at t_n
  // follow from them.
  int first = 0;
  if (c.restart) {
    const Checkpoint& saved = *c.restart;
    first = s.restoreShared(saved, dt, steps);
    c.system.scatterOwned(requiredState(saved, saved.velocity, "velocity"), s.v);
    c.system.scatterOwned(requiredState(saved, saved.acceleration, "acceleration"), s.a);
  }
  s.energy.stored = c.system.internalForce(s.d, internal);
  c.system.commitContact();
  s.dampingForce(s.v, damping);
  // t_n as the step that reached it computed it, so that a restart goes on bit for bit.
  s.externalForce(first > 0 ? (first - 1) * dt + dt : 0.0, load);
  s.energy.kinetic = s.kineticEnergy(s.v);
  if (!c.restart) {
    // a_0 = M^-1 (P_0 - F_0 - C v_0).
    s.a.update(1.0, load, -1.0, internal, 0.0);
    s.a.update(-1.0, damping, 1.0);
    s.a.elementWiseMultiply(1.0, s.inverseMass, s.a, 0.0);
    s.write(0, steps, 0.0, internal);
  }
  auto addState = [&](Checkpoint& checkpoint) {
    checkpoint.velocity = c.system.gatherGlobal(s.v);
    checkpoint.acceleration = c.system.gatherGlobal(s.a);
  };
  if (root)
    c.log << "fracsim: " << scheme << " (alpha " << k.alpha << ", beta " << k.beta << ", gamma "
          << k.gamma << "), " << steps << " steps of " << dt << " s\n";

  NewmarkStep nominal(s, k, dt);
  std::optional<NewmarkStep> cut; // the residual of a cut step, of its own length
  long totalIterations = 0;
  // One step [t, t + h]: false, with the state unchanged, when Newton does not converge.
  auto advance = [&](double t, double h) -> bool {
    const double next = t + h;
    if (h != dt)
      cut.emplace(s, k, h);
    NewmarkStep& step = h == dt ? nominal : *cut;
    s.externalForce(next, nextLoad);
    s.prescribedValues(next, prescribed);
    step.prepare(internal, damping, load, nextLoad);
    s.predict(h, prescribed, x);
    SolveReport report = solver.solve(step, x, prescribed);
    // Break the most critical links and solve the step again, until none violates; the
    // start-of-step forces then lose the broken links too.
    while (report.converged && s.breakLinksAndRefresh(x, next, internal)) {
      step.prepare(internal, damping, load, nextLoad);
      report = solver.solve(step, x, prescribed);
    }
    totalIterations += report.iterations;
    if (!report.converged)
      return false;
    step.kinematics(x, a1, v1);
    const double storedBefore = s.energy.stored, kineticBefore = s.kineticEnergy(s.v);
    s.energy.stored = c.system.internalForce(x, nextInternal);
    const double contactBefore = c.system.contactEnergy();
    c.system.commitContact();
    s.dampingForce(v1, nextDamping);
    increment.update(1.0, x, -1.0, s.d, 0.0);
    // Trapezoidal power of the loads (and of the supports, whose reactions are the residual of
    // the free equations at constrained dofs) and of the damping.
    mean.update(0.5, load, 0.5, nextLoad, 0.0);
    const double external = mean.dot(increment);
    mean.update(0.5, damping, 0.5, nextDamping, 0.0);
    const double dissipated = mean.dot(increment);
    Vector reactionNow(map), reactionNext(map);
    for (Vector* r : {&reactionNow, &reactionNext})
      r->putScalar(0.0);
    {
      // Reactions R = M a + F + C v - P at the constrained dofs, at t_n and t_{n+1}.
      const auto rn = reactionNow.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto r1 = reactionNext.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto m = s.mass.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto an = s.a.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto a1v = a1.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto fn = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto f1 = nextInternal.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto pn = load.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto p1 = nextLoad.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (int row : s.constrainedRows) {
        rn(row, 0) = m(row, 0) * an(row, 0) + fn(row, 0) - pn(row, 0);
        r1(row, 0) = m(row, 0) * a1v(row, 0) + f1(row, 0) - p1(row, 0);
      }
    }
    mean.update(0.5, reactionNow, 0.5, reactionNext, 0.0);
    const double supports = mean.dot(increment);
    s.d.update(1.0, x, 0.0);
    s.v.update(1.0, v1, 0.0);
    s.a.update(1.0, a1, 0.0);
    internal.update(1.0, nextInternal, 0.0);
    damping.update(1.0, nextDamping, 0.0);
    load.update(1.0, nextLoad, 0.0);
    s.energy.kinetic = s.kineticEnergy(s.v);
    s.energy.externalWork += external + supports;
    s.energy.damping += dissipated;
    // What the scheme itself adds or removes, from its discrete energy identity.
    s.energy.numerical += external + supports - dissipated - (s.energy.kinetic - kineticBefore) -
                          (s.energy.stored - storedBefore) -
                          (c.system.contactEnergy() - contactBefore);
    return true;
  };

  c.progress.start(steps, steps * dt);
  for (int n = first; n < steps; ++n) {
    const double next = (n + 1) * dt;
    s.advanceCutting(scheme, n + 1, steps, n * dt, dt, advance, internal);
    s.write(n + 1, steps, next, internal);
    s.checkpointOrStop(n + 1, steps, next, dt, internal, addState);
    c.progress.step(n + 1, next);
  }
  c.progress.finish();
  if (root)
    c.log << "fracsim: " << scheme << ": " << totalIterations << " Newton iterations in " << steps
          << " steps" << (s.cutSteps ? ", " + std::to_string(s.cutSteps) + " of them cut" : "")
          << "\n";
}

} // namespace fracsim
