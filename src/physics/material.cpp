#include "fracsim/physics/material.hpp"

#include "fracsim/base/parameters.hpp"
#include "fracsim/physics/parameter_lists.hpp"

namespace fracsim {

Teuchos::ParameterList materialValidParameters() {
  Teuchos::ParameterList list("Material");
  declareDouble(list, "Young's Modulus", 3.0e10, "Young's modulus E of the links [Pa]", positive());
  declareDouble(list, "Shear Modulus", 1.25e10, "Shear modulus G of the links [Pa]", positive());
  declareDouble(list, "Density", 2400.0, "Mass density rho of the cells [kg/m^3]", positive());
  declareDouble(list, "Shear Correction", 1.0,
                "Shear correction kappa: shear area A_s = kappa h t [-]", positive());
  return list;
}

Material readMaterial(const Teuchos::ParameterList& list) {
  return {list.get<double>("Young's Modulus"), list.get<double>("Shear Modulus"),
          list.get<double>("Density"), list.get<double>("Shear Correction")};
}

} // namespace fracsim
