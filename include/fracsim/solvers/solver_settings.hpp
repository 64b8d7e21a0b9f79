#pragma once
// What the deck says of the nonlinear solves (the Newton settings fracsim owns, and NOX's and
// Stratimikos' own lists, passed on as they are), read once at set-up. No Trilinos solver
// header here: the time settings of the deck include it.

#include <Teuchos_ParameterList.hpp>

namespace fracsim {

/// Settings of the nonlinear solve that fracsim owns (the rest is NOX's and Stratimikos' lists).
struct NewtonSettings {
  double relativeTolerance = 1e-10; ///< ||r|| <= this * ||r0|| converges
  double absoluteTolerance = 1e-8;  ///< ||r|| <= this [N] converges
  /// ... or ||dx|| <= this * ||x||, which the residual of a
  /// slender lattice cannot always show: round-off of EA times the strain floors it.
  double updateTolerance = 1e-10;
  int maxIterations = 25;
};

/// Everything a nonlinear solver of a run is configured with.
struct SolverSettings {
  NewtonSettings newton;
  Teuchos::ParameterList nonlinear; ///< Time Integrator/Nonlinear Solver, NOX's list
  Teuchos::ParameterList linear;    ///< Time Integrator/Linear Solver, Stratimikos' list
};

/// Declares "Nonlinear Relative Tolerance", "Nonlinear Absolute Tolerance", "Nonlinear Update
/// Tolerance" and "Maximum Nonlinear Iterations" in the Time Integrator valid list.
void declareNewtonParameters(Teuchos::ParameterList& list);

/// The Newton settings of a validated Time Integrator list.
NewtonSettings readNewtonSettings(const Teuchos::ParameterList& list);

/// The solver settings of a validated Time Integrator list.
SolverSettings readSolverSettings(const Teuchos::ParameterList& timeIntegrator);

} // namespace fracsim
