#pragma once
// Elastic constants of the links and density of the cells (docs/model.md, "Lattice"); the deck's
// Material list is in physics/parameter_lists.hpp.

namespace fracsim {

/// The material every link and cell is made of, in SI units.
struct Material {
  double youngsModulus = 0.0;   ///< E [Pa]
  double shearModulus = 0.0;    ///< G [Pa]
  double density = 0.0;         ///< rho [kg/m^3]
  double shearCorrection = 1.0; ///< kappa: shear area A_s = kappa A
};

} // namespace fracsim
