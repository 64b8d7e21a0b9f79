#include "fracsim/time/time_settings.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/time/stepper.hpp"

#include <sstream>

namespace fracsim {

std::vector<std::string> stepperTypes() {
  return Registry<Stepper>::instance().names();
}

Teuchos::ParameterList timeIntegratorValidParameters() {
  Teuchos::ParameterList list("Time Integrator");
  const auto& registry = Registry<Stepper>::instance();
  std::string schemes;
  for (const auto& name : registry.names())
    schemes +=
        (schemes.empty() ? "" : ", ") + name + " (" + registry.create(name)->traits().summary + ")";
  declareChoice(list, "Type", "Central Difference", stepperTypes(),
                "The time-stepping scheme, configured by the sublist of the same name: " + schemes);
  declareDouble(list, "Time Step", 1.0e-7, "Time step dt [s]", positive());
  declareDouble(list, "Final Time", 1.0e-3, "End of the simulated interval [s]", positive());
  declareDouble(list, "Rayleigh Mass Coefficient", 0.0, "a0 of the damping C = a0 M + a1 K0 [1/s]",
                nonNegative());
  declareDouble(list, "Rayleigh Stiffness Coefficient", 0.0,
                "a1 of the damping C = a0 M + a1 K0 [s]", nonNegative());

  declareInt(list, "Maximum Step Cuts", 4,
             "Implicit schemes: how many times a step whose Newton solve does not converge is "
             "halved (into 2, 4, ... sub-steps; 4: down to dt/16) before the run stops",
             closed(0, 20));
  declareNewtonParameters(list);

  // Every scheme declares its own sublist.
  for (const auto& name : registry.names())
    list.set(name, registry.create(name)->validParameters());

  list.sublist("Nonlinear Solver", false,
               "A NOX parameter list, passed to NOX as it is (default: \"Line Search Based\" "
               "with a full Newton step; a \"Status Tests\" sublist in NOX's format replaces "
               "fracsim's convergence tests)");
  list.sublist("Linear Solver", false,
               "A Stratimikos parameter list, passed to Stratimikos as it is (default: Amesos2 "
               "KLU2 on one rank, Belos GMRES with Ifpack2 block Jacobi on several)");
  return list;
}

TimeSettings readTimeSettings(const Teuchos::ParameterList& list, const std::string& path) {
  TimeSettings settings{list.get<std::string>("Type"),
                        list.get<double>("Time Step"),
                        list.get<double>("Final Time"),
                        list.get<double>("Rayleigh Mass Coefficient"),
                        list.get<double>("Rayleigh Stiffness Coefficient"),
                        list.get<int>("Maximum Step Cuts"),
                        readSolverSettings(list)};
  if (settings.finalTime < settings.timeStep) {
    std::ostringstream message;
    message << path << "/Final Time: " << settings.finalTime << " s is below the Time Step "
            << settings.timeStep << " s";
    throw InputError(message.str());
  }
  return settings;
}

void checkStepCount(double steps, const std::string& path) {
  // The steps are counted in int: a count beyond it wrapped (Time Step 4e-13 over 1e-3 s ran one
  // step), and one near it would run for years.
  if (!(steps <= kMaxSteps)) {
    std::ostringstream message;
    message << path << "/Time Step: Final Time / Time Step is " << steps
            << " steps, more than fracsim takes (" << kMaxSteps << ")";
    throw InputError(message.str());
  }
}

std::unique_ptr<Stepper> createStepper(const Teuchos::ParameterList& list) {
  auto stepper = Registry<Stepper>::instance().create(list.get<std::string>("Type"));
  stepper->readSettings(list);
  return stepper;
}

} // namespace fracsim
