#pragma once
// A bound of the highest eigenfrequency of the lattice, from which the explicit scheme takes
// its critical time step (docs/model.md): Gershgorin's on the mass-scaled initial stiffness,
// link by link, without assembling any matrix.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/parallel/dof_constraints.hpp"
#include "fracsim/parallel/dof_layout.hpp"
#include "fracsim/parallel/local_links.hpp"

namespace fracsim {

/// The Gershgorin bound of omega_max^2, the largest row sum of |K0_ij| / sqrt(m_i m_j) over the
/// free dofs, with K0 the tangent of the undeformed lattice of the intact and broken links
/// alike and the lumped masses (m, m, J) of `lattice` (collective) [1/s^2].
double initialStiffnessGershgorinBound(const Lattice& lattice, const DofLayout& layout,
                                       const LocalLinks& links, const DofConstraints& constraints);

} // namespace fracsim
