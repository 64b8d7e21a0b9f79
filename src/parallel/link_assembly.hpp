#pragma once
// The one loop over a rank's links that every force kernel is (docs/parallel.md): gather the
// link's six dofs, let the contribution compute its force (and whatever else it adds: a
// fracture index, a tangent block), book the energy of the links this rank owns and scatter the
// force into the rows of the owned nodes. Written once, so that each row sums its links in
// local, hence global, link order in every kernel alike.

#include "fracsim/parallel/kokkos_device.hpp"
#include "fracsim/parallel/local_links.hpp"

#include <Kokkos_Core.hpp>

namespace fracsim {

/// Reads a link's six dofs (u v psi of its first node, then of its second) from the gathered
/// dofs.
template <class Dofs>
KOKKOS_INLINE_FUNCTION void gatherDofs(const LinkEnds& ends, const Dofs& gathered,
                                       double linkDofs[6]) {
  const int first = 3 * ends.first, second = 3 * ends.second;
  linkDofs[0] = gathered(first);
  linkDofs[1] = gathered(first + 1);
  linkDofs[2] = gathered(first + 2);
  linkDofs[3] = gathered(second);
  linkDofs[4] = gathered(second + 1);
  linkDofs[5] = gathered(second + 2);
}

/// Adds a link's six force components to the rows of its owned nodes (ghost nodes' rows are
/// another rank's).
template <class Force>
KOKKOS_INLINE_FUNCTION void scatterForce(const LinkEnds& ends, int numOwned, const double local[6],
                                         const Force& f) {
  for (int a = 0; a < 2; ++a) {
    const int node = ends[a];
    if (node >= numOwned)
      continue;
    for (int i = 0; i < 3; ++i)
      Kokkos::atomic_add(&f(3 * node + i), local[3 * a + i]);
  }
}

/// Runs `contribution` on every intact local link of `links` at the `gathered` dofs, adds
/// the forces it returns to `force` (owned rows; numOwned owned nodes) and returns the sum of
/// its energies over the links this rank owns. A contribution is called as
///   double contribution(int k, const LinkEnds& ends, const double dofs[6], double force[6],
///                       bool owned)
/// for local link k, with `owned` whether this rank books the link (and so checks fracture).
template <class Contribution, class Dofs, class Force>
double assembleLinks(const char* name, const LocalLinks& links, const Dofs& gathered, int numOwned,
                     const Force& force, const Contribution& contribution) {
  const auto ends = links.ends;
  const auto states = links.state;
  double energy = 0.0;
  Kokkos::parallel_reduce(
      name, Kokkos::RangePolicy<ExecutionSpace>(0, ends.extent(0)),
      KOKKOS_LAMBDA(const int k, double& sum) {
        const unsigned char state = states(k);
        if (!(state & link_state::kIntact))
          return;
        const LinkEnds linkEnds = ends(k);
        const bool owned = (state & link_state::kCountsEnergy) != 0;
        double dofs[6], local[6];
        gatherDofs(linkEnds, gathered, dofs);
        const double w = contribution(k, linkEnds, dofs, local, owned);
        if (owned)
          sum += w;
        scatterForce(linkEnds, numOwned, local, force);
      },
      energy);
  return energy;
}

} // namespace fracsim
