// Time Integrator/Type = Static: quasi-static equilibrium in load steps (docs/model.md,
// "Static"). Loads and prescribed displacements are evaluated at the pseudo-times t_k = k T / n
// of the n = Load Steps increments up to T = Final Time; each step is solved by Newton from the
// previous equilibrium.

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/geometry/lattice.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/solvers/static_problem.hpp"
#include "fracsim/time/fracture_state.hpp"
#include "fracsim/time/run_context.hpp"
#include "fracsim/time/stepper.hpp"
#include "fracsim/time/time_settings.hpp"

#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// Quasi-static load stepping with Newton at each step.
class StaticStepper : public Stepper {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Static");
    declareInt(list, "Load Steps", 10,
               "Increments from t = 0 to Final Time; loads and prescribed displacements are "
               "evaluated at these pseudo-times, and every step is written",
               closed(1, 1.0e9));
    return list;
  }

  void readSettings(const Teuchos::ParameterList& timeIntegrator) override {
    steps_ = timeIntegrator.sublist("Static").get<int>("Load Steps");
  }

  double plannedSteps(const TimeSettings& /*time*/) const override { return steps_; }

  StepperTraits traits() const override {
    StepperTraits traits;
    traits.name = "Static";
    traits.summary = "quasi-static load steps";
    traits.restartable = false;
    traits.writesEveryStep = true;
    traits.stepName = "load step";
    return traits;
  }

  StepPlan initialize(RunContext& run, MotionState& state) override {
    run_ = &run;
    state_ = &state;
    finalTime_ = run.time.finalTime;
    state.atRest = true;
    const int numNodes = run.lattice.numNodes();
    constrained_ = constrainedDofs(run.conditions, numNodes);
    ownedConditions_ =
        std::make_unique<OwnedConditions>(run.conditions, run.system.ownedNodes(), numNodes);
    run.system.setConstrainedDofs(constrained_, run.system.typicalStiffness());
    state.supportRows = ownedConditions_->constrainedRows();
    state.supportReaction.assign(state.supportRows.size(), 0.0);
    solver_ = std::make_unique<NonlinearSolver>(run.system, run.time.solver, Jacobian::Stiffness,
                                                constrained_);
    problem_ = std::make_unique<StaticProblem>(run.system);
    const auto& map = run.system.ownedMap();
    prescribed_ = std::make_unique<Vector>(map);
    previousDisplacement_ = std::make_unique<Vector>(map);
    previousInternal_ = std::make_unique<Vector>(map);
    return {steps_, finalTime_ / steps_};
  }

  /// The lattice starts unloaded, at rest, with zero internal force.
  void start(int /*first*/) override {}

  bool takeStep(int k, double /*start*/, double /*length*/, bool /*fieldStep*/) override {
    MotionState& state = *state_;
    LinkSystem& system = run_->system;
    Vector &x = state.displacement, &internal = state.internalForce, &prescribed = *prescribed_;
    const bool root = system.comm()->getRank() == 0;
    const double t = stepTime(k);
    prescribed.putScalar(0.0);
    ownedConditions_->setPrescribedValues(
        t, prescribed.getLocalViewHost(Tpetra::Access::ReadWrite).data());
    problem_->externalForce().putScalar(0.0);
    ownedConditions_->addExternalForces(
        t, problem_->externalForce().getLocalViewHost(Tpetra::Access::ReadWrite).data());
    previousDisplacement_->update(1.0, x, 0.0);
    previousInternal_->update(1.0, internal, 0.0);
    // Start from the prescribed values: Newton then never has to move constrained dofs.
    {
      const auto xv = x.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto pv = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (int row : ownedConditions_->constrainedRows())
        xv(row, 0) = pv(row, 0);
    }
    SolveReport report = solver_->solve(*problem_, x, prescribed);
    // Break the most critical links and solve the step again, until none violates.
    int resolves = 0;
    auto& fracture = run_->fracture;
    while (report.converged && fracture.breakLinks(x, t, fracture.maxBreaksPerSolve()) > 0) {
      report = solver_->solve(*problem_, x, prescribed);
      ++resolves;
    }
    if (root && resolves > 0)
      run_->log << "fracsim: load step " << k << ": " << resolves
                << " re-solves after links broke\n";
    if (!report.converged) {
      std::ostringstream message;
      message << "Static: load step " << k << " of " << steps_ << " (t = " << t
              << " s) did not converge in " << report.iterations << " Newton iterations (||r|| = "
              << (report.residualNorms.empty() ? NAN : report.residualNorms.back()) << " N)";
      throw SolutionError(message.str());
    }
    state.energy.stored = system.internalForce(x, internal);
    system.commitContact();
    // What the supports apply at equilibrium: R = F_int - F_ext at the prescribed dofs.
    {
      const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto fe = problem_->externalForce().getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t i = 0; i < state.supportRows.size(); ++i)
        state.supportReaction[i] = fi(state.supportRows[i], 0) - fe(state.supportRows[i], 0);
    }
    // External work of loads and supports: at equilibrium they balance F_int, so the
    // trapezoidal rule on F_int . dx integrates their power.
    Vector increment(system.ownedMap());
    increment.update(1.0, x, -1.0, *previousDisplacement_, 0.0);
    Vector meanForce(system.ownedMap());
    meanForce.update(0.5, internal, 0.5, *previousInternal_, 0.0);
    state.energy.externalWork += meanForce.dot(increment);
    if (root)
      run_->log << "fracsim: load step " << k << "/" << steps_ << " (t = " << t
                << " s): " << report.iterations << " Newton iterations, ||r|| "
                << report.residualNorms.front() << " -> " << report.residualNorms.back() << " N\n";
    return true;
  }

  double stepTime(int k) const override { return finalTime_ * k / steps_; }

private:
  int steps_ = 0;
  double finalTime_ = 0.0;
  RunContext* run_ = nullptr;
  MotionState* state_ = nullptr;
  std::vector<char> constrained_;
  std::unique_ptr<OwnedConditions> ownedConditions_;
  std::unique_ptr<NonlinearSolver> solver_;
  std::unique_ptr<StaticProblem> problem_;
  std::unique_ptr<Vector> prescribed_, previousDisplacement_, previousInternal_;
};

const Registrar<Stepper, StaticStepper> registrar("Static");

} // namespace

} // namespace fracsim
