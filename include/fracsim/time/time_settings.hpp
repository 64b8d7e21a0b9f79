#pragma once
// The Time Integrator list of the deck: the settings every scheme shares, and one sublist per
// registered scheme (time/stepper.hpp), which each scheme declares itself.

#include "fracsim/solvers/solver_settings.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>
#include <vector>

namespace fracsim {

class Stepper;

/// The scheme names users may give as Time Integrator/Type: the registered steppers.
std::vector<std::string> stepperTypes();

/// The valid Time Integrator list.
Teuchos::ParameterList timeIntegratorValidParameters();

/// The most steps a run takes (Final Time / Time Step): the steps are counted in int.
inline constexpr double kMaxSteps = 2147483647.0;

/// Refuses (InputError naming `path`/Time Step) a run of more than kMaxSteps steps.
void checkStepCount(double steps, const std::string& path);

/// The settings every scheme shares.
struct TimeSettings {
  std::string type;
  double timeStep = 0.0;          ///< dt [s]
  double finalTime = 0.0;         ///< end of the run [s]
  double rayleighMass = 0.0;      ///< a0 of C = a0 M + a1 K0 [1/s]
  double rayleighStiffness = 0.0; ///< a1 of C = a0 M + a1 K0 [s]
  int maxStepCuts = 0;            ///< halvings of a step whose Newton solve does not converge
  SolverSettings solver;          ///< of the implicit and static schemes' Newton solves
};

/// The shared settings of a validated Time Integrator list; InputError naming `path` when the
/// final time is below the time step.
TimeSettings readTimeSettings(const Teuchos::ParameterList& list, const std::string& path);

/// The stepper of a validated Time Integrator list, its settings read.
std::unique_ptr<Stepper> createStepper(const Teuchos::ParameterList& list);

} // namespace fracsim
