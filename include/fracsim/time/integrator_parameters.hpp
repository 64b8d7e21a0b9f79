#pragma once
// The Time Integrator list (MODEL.md section 5, INPUT.md): the settings every scheme shares, and
// one sublist per registered scheme (time/integrator.hpp), which each scheme declares itself.

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace fracsim {

/// The scheme names users may give as Time Integrator/Type: the registered integrators.
std::vector<std::string> integratorTypes();

/// The valid Time Integrator list.
Teuchos::ParameterList timeIntegratorValidParameters();

/// The settings every scheme shares.
struct TimeSettings {
  std::string type;
  double timeStep = 0.0;          ///< dt [s]
  double finalTime = 0.0;         ///< end of the run [s]
  double rayleighMass = 0.0;      ///< a0 of C = a0 M + a1 K0 [1/s]
  double rayleighStiffness = 0.0; ///< a1 of C = a0 M + a1 K0 [s]
};

/// The shared settings of a validated Time Integrator list; InputError naming `path` when the
/// final time is below the time step.
TimeSettings readTimeSettings(const Teuchos::ParameterList& list, const std::string& path);

} // namespace fracsim
