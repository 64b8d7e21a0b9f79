#include "fracsim/physics/contact.hpp"

#include "fracsim/io/parameters.hpp"

namespace fracsim {

Teuchos::ParameterList contactValidParameters() {
  Teuchos::ParameterList list("Contact");
  list.set("Enabled", true, "Whether unlinked cells that overlap repel each other");
  declareDouble(list, "Penalty Stiffness", 1.0e13,
                "Normal penalty k_p: force = k_p * overlap area * thickness [N/m^3]; of the "
                "order of E / cell size",
                positive());
  declareDouble(list, "Friction Coefficient", 0.0, "Coulomb friction coefficient mu [-]",
                nonNegative());
  return list;
}

ContactParameters readContactParameters(const Teuchos::ParameterList& list) {
  return {list.get<bool>("Enabled"), list.get<double>("Penalty Stiffness"),
          list.get<double>("Friction Coefficient")};
}

} // namespace fracsim
