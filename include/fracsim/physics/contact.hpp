#pragma once
// Parameters of the penalty contact between unlinked cells (docs/model.md, "Contact"); the law is
// in physics/polygon_contact.hpp, the search and assembly in parallel/contact_system.hpp, the
// deck's Contact list in physics/parameter_lists.hpp.

namespace fracsim {

/// Contact settings, in SI units.
struct ContactParameters {
  bool enabled = true;
  double penaltyStiffness = 0.0;    ///< k_p [N/m^3]; 0: from the links' stiffness
  double frictionCoefficient = 0.0; ///< Coulomb mu [-]
};

} // namespace fracsim
