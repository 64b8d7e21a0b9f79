#include "fracsim/physics/contact.hpp"

#include "fracsim/base/parameters.hpp"
#include "fracsim/physics/parameter_lists.hpp"

namespace fracsim {

Teuchos::ParameterList contactValidParameters() {
  Teuchos::ParameterList list("Contact");
  list.set("Enabled", true, "Whether unlinked cells that overlap repel each other");
  declareDouble(list, "Penalty Stiffness", 0.0,
                "Normal penalty k_p [N/m^3]: potential k_p t A^2 / (2 l) for an overlap area A "
                "of two cells of mean size l, so that faces pressed by a depth d carry the "
                "pressure k_p d; 0 picks mean(EA / l_link) / (t l): a closed crack is then as "
                "stiff as the links it replaced, and the explicit critical step stays the links'",
                nonNegative());
  declareDouble(list, "Friction Coefficient", 0.0, "Coulomb friction coefficient mu [-]",
                nonNegative());
  return list;
}

ContactParameters readContactParameters(const Teuchos::ParameterList& list) {
  return {list.get<bool>("Enabled"), list.get<double>("Penalty Stiffness"),
          list.get<double>("Friction Coefficient")};
}

} // namespace fracsim
