#include "fracsim/solvers/solver_settings.hpp"

#include "fracsim/base/parameters.hpp"

namespace fracsim {

void declareNewtonParameters(Teuchos::ParameterList& list) {
  declareDouble(list, "Nonlinear Relative Tolerance", 1e-10,
                "Newton converges when ||r|| <= this * ||r0|| (two-norm of the residual)",
                positive());
  declareDouble(list, "Nonlinear Absolute Tolerance", 1e-8, "... or when ||r|| <= this [N]",
                positive());
  declareDouble(list, "Nonlinear Update Tolerance", 1e-10,
                "... or when ||dx|| <= this * ||x|| (two-norms over all dofs)", positive());
  declareInt(list, "Maximum Nonlinear Iterations", 25,
             "Newton iterations before a step is declared failed", closed(1, 1000));
}

NewtonSettings readNewtonSettings(const Teuchos::ParameterList& list) {
  return {list.get<double>("Nonlinear Relative Tolerance"),
          list.get<double>("Nonlinear Absolute Tolerance"),
          list.get<double>("Nonlinear Update Tolerance"),
          list.get<int>("Maximum Nonlinear Iterations")};
}

SolverSettings readSolverSettings(const Teuchos::ParameterList& timeIntegrator) {
  return {readNewtonSettings(timeIntegrator), timeIntegrator.sublist("Nonlinear Solver"),
          timeIntegrator.sublist("Linear Solver")};
}

} // namespace fracsim
