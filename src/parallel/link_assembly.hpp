#pragma once
// The one loop over a rank's links that every force kernel is (docs/parallel.md): gather the
// link's six dofs, let the contribution compute its force (and whatever else it adds: a
// fracture index, a tangent block), book the energy of the links this rank owns and put the
// force into the rows of the owned nodes. Written once, so that each row sums its links in
// local, hence global, link order in every kernel alike.
//
// The rows get the forces in one of two ways, with the same bits: as the links are computed
// (one thread: nothing else adds to a row meanwhile), or, when the kernels run concurrently,
// from each link's forces stored by the loop and then gathered node by node, each node adding
// its links in link order (LinkRows). The energies are summed in blocks of kLinksPerItem links
// added in block order (parallel/ordered_sums.hpp). So results do not depend on the thread
// count, as they do not on the rank count.

#include "fracsim/parallel/kokkos_device.hpp"
#include "fracsim/parallel/local_links.hpp"
#include "fracsim/parallel/ordered_sums.hpp"

#include <Kokkos_Core.hpp>

namespace fracsim {

/// Links per work item of the link loop: each item sums its links' energy in registers.
constexpr int kLinksPerItem = 64;

/// Where the link loop leaves the forces for the rows to gather node by node, when the kernels
/// run concurrently (absent: the loop adds them to the rows itself).
struct LinkRows {
  NodeIncidence incidence;                     ///< the owned nodes' links
  Kokkos::View<double* [6], DeviceType> force; ///< per local link, as linkForce returns it
};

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
/// another rank's). Only where the kernels run on one thread (otherwise the rows are gathered
/// by node): plain additions, since an atomic one costs a locked compare-and-swap loop per
/// double wherever Kokkos has a threaded backend (a third of the one-thread rate of a build with
/// OpenMP).
template <class Force>
KOKKOS_INLINE_FUNCTION void scatterForce(const LinkEnds& ends, int numOwned, const double local[6],
                                         const Force& f) {
  for (int a = 0; a < 2; ++a) {
    const int node = ends[a];
    if (node >= numOwned)
      continue;
    for (int i = 0; i < 3; ++i)
      f(3 * node + i) += local[3 * a + i];
  }
}

/// Adds to each owned node's rows of `force` the forces its intact links left in `rows`, in
/// link order.
template <class Force>
void gatherLinkForces(const LinkRows& rows, const LocalLinks& links, int numOwned,
                      const Force& force) {
  const auto start = rows.incidence.start;
  const auto entry = rows.incidence.entry;
  const auto linkForce = rows.force;
  const auto states = links.state;
  Kokkos::parallel_for(
      "link forces into rows", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned),
      KOKKOS_LAMBDA(const int node) {
        double f[3] = {force(3 * node), force(3 * node + 1), force(3 * node + 2)};
        for (int e = start(node); e < start(node + 1); ++e) {
          const int k = entry(e) / 2, a = entry(e) % 2;
          if (!(states(k) & link_state::kIntact))
            continue;
          for (int i = 0; i < 3; ++i)
            f[i] += linkForce(k, 3 * a + i);
        }
        for (int i = 0; i < 3; ++i)
          force(3 * node + i) = f[i];
      });
}

/// Runs `contribution` on every intact local link of `links` at the `gathered` dofs, adds
/// the forces it returns to `force` (owned rows; numOwned owned nodes) and returns the sum of
/// its energies over the links this rank owns. A contribution is called as
///   double contribution(int k, const LinkEnds& ends, const double dofs[6], double force[6],
///                       bool owned)
/// for local link k, with `owned` whether this rank books the link (and so checks fracture).
/// With `rows`, the forces reach `force` through it (LinkRows).
template <class Contribution, class Dofs, class Force>
double assembleLinks(const char* name, const LocalLinks& links, const Dofs& gathered, int numOwned,
                     const Force& force, const Contribution& contribution,
                     const LinkRows* rows = nullptr) {
  const auto ends = links.ends;
  const auto states = links.state;
  const int numLinks = static_cast<int>(ends.extent(0));
  const bool byNode = rows != nullptr;
  const Kokkos::View<double* [6], DeviceType> linkForce =
      byNode ? rows->force : decltype(rows->force)();
  const auto energy = orderedSums<1>(
      name, (numLinks + kLinksPerItem - 1) / kLinksPerItem,
      KOKKOS_LAMBDA(const int item, double part[1]) {
        double sum = 0.0;
        const int first = item * kLinksPerItem;
        const int end = numLinks - first < kLinksPerItem ? numLinks : first + kLinksPerItem;
        for (int k = first; k < end; ++k) {
          const unsigned char state = states(k);
          if (!(state & link_state::kIntact))
            continue;
          const LinkEnds linkEnds = ends(k);
          const bool owned = (state & link_state::kCountsEnergy) != 0;
          double dofs[6], local[6];
          gatherDofs(linkEnds, gathered, dofs);
          const double w = contribution(k, linkEnds, dofs, local, owned);
          if (owned)
            sum += w;
          if (byNode)
            for (int i = 0; i < 6; ++i)
              linkForce(k, i) = local[i];
          else
            scatterForce(linkEnds, numOwned, local, force);
        }
        part[0] = sum;
      });
  if (byNode)
    gatherLinkForces(*rows, links, numOwned, force);
  return energy[0];
}

} // namespace fracsim
