#include "fracsim/physics/fracture.hpp"

#include "fracsim/io/parameters.hpp"

namespace fracsim {

Teuchos::ParameterList fractureValidParameters() {
  Teuchos::ParameterList list("Fracture");
  list.set("Enabled", true, "Whether links break (false: the lattice stays elastic)");
  declareDouble(list, "Critical Strain Mean", 1.0e-4,
                "Mean of the tensile strain threshold eps_cr [-]", positive());
  declareDouble(list, "Critical Strain Std Dev", 2.0e-5,
                "Standard deviation of eps_cr (Gaussian truncated to positive values) [-]",
                nonNegative());
  declareDouble(list, "Critical Rotation Mean", 1.0e-3,
                "Mean of the relative rotation threshold psi_cr [rad]", positive());
  declareDouble(list, "Critical Rotation Std Dev", 2.0e-4,
                "Standard deviation of psi_cr (Gaussian truncated to positive values) [rad]",
                nonNegative());
  declareInt(list, "Seed", 1,
             "Seed of the thresholds; each link draws from (seed, link id), whatever the ranks",
             nonNegative());
  return list;
}

FractureParameters readFractureParameters(const Teuchos::ParameterList& list) {
  return {list.get<bool>("Enabled"),
          list.get<double>("Critical Strain Mean"),
          list.get<double>("Critical Strain Std Dev"),
          list.get<double>("Critical Rotation Mean"),
          list.get<double>("Critical Rotation Std Dev"),
          list.get<int>("Seed")};
}

} // namespace fracsim
