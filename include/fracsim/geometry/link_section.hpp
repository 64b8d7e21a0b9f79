#pragma once
// The rectangular section of a link (docs/model.md, "Lattice"): its facet length h times the
// lattice's thickness t. Device-callable, so that the lattice and the kernels share one formula.

#include <Kokkos_Macros.hpp>

namespace fracsim {

/// Section area A = h t [m^2] of a link of facet length h in a lattice of thickness t.
KOKKOS_INLINE_FUNCTION double sectionArea(double facet, double thickness) {
  return facet * thickness;
}

/// Second moment I = t h^3 / 12 [m^4] of that section.
KOKKOS_INLINE_FUNCTION double sectionSecondMoment(double facet, double thickness) {
  return thickness * facet * facet * facet / 12.0;
}

} // namespace fracsim
