#pragma once
// Parameters of the brittle link-failure criterion (MODEL.md section 3). The criterion itself
// lands with the fracture issue.

#include <Teuchos_ParameterList.hpp>

namespace fracsim {

/// Means and standard deviations of the truncated Gaussian thresholds, and their seed.
struct FractureParameters {
  bool enabled = true;
  double criticalStrainMean = 0.0;     ///< mean of eps_cr [-]
  double criticalStrainStdDev = 0.0;   ///< standard deviation of eps_cr [-]
  double criticalRotationMean = 0.0;   ///< mean of psi_cr [rad]
  double criticalRotationStdDev = 0.0; ///< standard deviation of psi_cr [rad]
  int seed = 1;
};

/// The valid Fracture list.
Teuchos::ParameterList fractureValidParameters();

/// The fracture parameters of a validated Fracture list.
FractureParameters readFractureParameters(const Teuchos::ParameterList& list);

} // namespace fracsim
