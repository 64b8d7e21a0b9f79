// Time Integrator/Type = Static: quasi-static equilibrium in load steps (MODEL.md section 5).
// Loads and prescribed displacements are evaluated at the pseudo-times t_k = k T / n of the
// n = Load Steps increments up to T = Final Time; each step is solved by Newton from the
// previous equilibrium.

#include "fracsim/app/interruption.hpp"
#include "fracsim/app/simulation.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/io/progress.hpp"
#include "fracsim/io/run_output.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/registry.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/solvers/static_problem.hpp"
#include "fracsim/time/fracture_state.hpp"
#include "fracsim/time/integrator.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// The values of a per-global-dof array at the owned dofs, into a Tpetra vector.
/// Quasi-static load stepping with Newton at each step.
class StaticIntegrator : public Integrator {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Static");
    declareInt(list, "Load Steps", 10,
               "Increments from t = 0 to Final Time; loads and prescribed displacements are "
               "evaluated at these pseudo-times, and every step is written",
               closed(1, 1.0e9));
    return list;
  }

  void run(IntegratorContext& c) override {
    const Model& model = c.model;
    const Teuchos::ParameterList& parameters = model.deck.sublist("Time Integrator");
    const int steps = parameters.sublist("Static").get<int>("Load Steps");
    const double finalTime = model.time.finalTime;
    const int numNodes = model.lattice.numNodes();
    const auto& ownedNodes = c.system.ownedNodes();
    const bool root = c.system.comm()->getRank() == 0;

    const auto constrained = constrainedDofs(model.conditions, numNodes);
    const OwnedConditions ownedConditions(model.conditions, ownedNodes, numNodes);
    c.system.setConstrainedDofs(constrained, c.system.typicalStiffness());
    NonlinearSolver solver(c.system, parameters, constrained);
    StaticProblem problem(c.system);
    Vector x(c.system.ownedMap()), prescribed(c.system.ownedMap()), internal(c.system.ownedMap()),
        previousX(c.system.ownedMap()), previousInternal(c.system.ownedMap());

    EnergyTerms energy;
    auto write = [&](double t) {
      const auto displacement = x.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto force = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      StepState state;
      state.time = t;
      state.displacement = displacement.data();
      state.internalForce = force.data();
      state.linkBroken = &c.fracture.broken();
      state.energy = energy;
      state.energy.fracture = c.fracture.energy();
      state.energy.contact = c.system.contactEnergy();
      c.output.write(state);
    };
    write(0.0);
    c.progress.start(steps, finalTime);
    for (int k = 1; k <= steps; ++k) {
      const double t = finalTime * k / steps;
      prescribed.putScalar(0.0);
      ownedConditions.setPrescribedValues(
          t, prescribed.getLocalViewHost(Tpetra::Access::ReadWrite).data());
      problem.externalForce().putScalar(0.0);
      ownedConditions.addExternalForces(
          t, problem.externalForce().getLocalViewHost(Tpetra::Access::ReadWrite).data());
      previousX.update(1.0, x, 0.0);
      previousInternal.update(1.0, internal, 0.0);
      // Start from the prescribed values: Newton then never has to move constrained dofs.
      {
        const auto xv = x.getLocalViewHost(Tpetra::Access::ReadWrite);
        const auto pv = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (std::size_t i = 0; i < ownedNodes.size(); ++i)
          for (int d = 0; d < 3; ++d)
            if (constrained[3 * static_cast<std::size_t>(ownedNodes[i]) + d])
              xv(3 * i + d, 0) = pv(3 * i + d, 0);
      }
      SolveReport report = solver.solve(problem, x, prescribed);
      // Break the most critical links and solve the step again, until none violates.
      int resolves = 0;
      while (report.converged && c.fracture.breakLinks(x, t, c.fracture.maxBreaksPerSolve()) > 0) {
        report = solver.solve(problem, x, prescribed);
        ++resolves;
      }
      if (root && resolves > 0)
        c.log << "fracsim: load step " << k << ": " << resolves << " re-solves after links broke\n";
      if (!report.converged) {
        std::ostringstream message;
        message << "Static: load step " << k << " of " << steps << " (t = " << t
                << " s) did not converge in " << report.iterations << " Newton iterations (||r|| = "
                << (report.residualNorms.empty() ? NAN : report.residualNorms.back()) << " N)";
        throw SolutionError(message.str());
      }
      energy.stored = c.system.internalForce(x, internal);
      c.system.commitContact();
      // External work of loads and supports: at equilibrium they balance F_int, so the
      // trapezoidal rule on F_int . dx integrates their power.
      Vector step(c.system.ownedMap());
      step.update(1.0, x, -1.0, previousX, 0.0);
      Vector meanForce(c.system.ownedMap());
      meanForce.update(0.5, internal, 0.5, previousInternal, 0.0);
      energy.externalWork += meanForce.dot(step);
      if (root)
        c.log << "fracsim: load step " << k << "/" << steps << " (t = " << t
              << " s): " << report.iterations << " Newton iterations, ||r|| "
              << report.residualNorms.front() << " -> " << report.residualNorms.back() << " N\n";
      write(t);
      if (const int signal = stopSignal(c.system.mpiComm(), k))
        throw Interrupted(
            stopMessage("Static", signal,
                        "load step " + std::to_string(k) + " of " + std::to_string(steps), t,
                        model.output.directory),
            signal);
      c.progress.step(k, t);
    }
    c.progress.finish();
  }
};

const Registrar<Integrator, StaticIntegrator> registrar("Static");

} // namespace

} // namespace fracsim
