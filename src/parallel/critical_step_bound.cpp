#include "fracsim/parallel/critical_step_bound.hpp"

#include "fracsim/compressed_rows.hpp"
#include "fracsim/physics/reissner_link.hpp"

#include <Teuchos_CommHelpers.hpp>

namespace fracsim {

double initialStiffnessGershgorinBound(const Lattice& lattice, const DofLayout& layout,
                                       const LocalLinks& links, const DofConstraints& constraints) {
  // Per owned node: the sum of its links' diagonal 3x3 blocks, and per dof the sum of
  // |K_rc| / sqrt(m_r m_c) over the free dofs of the nodes linked to it (one link per pair, so
  // each off-diagonal entry of K0 is one link's). Each node sums its own links, in link order
  // (the order an accumulation over the links adds them in), from a list of its links: no
  // accumulator per node, which made this the peak of an explicit run (120 bytes per node).
  const int numOwned = layout.numOwnedNodes();
  const auto endsHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), links.ends);
  const int numLocalLinks = static_cast<int>(endsHost.extent(0));
  // Row i of the incidence: 2 k + a for each link k whose end a is owned node i, in link order.
  const CompressedRows incidenceRows = compressedRows(numOwned, [&](const auto& add) {
    for (int k = 0; k < numLocalLinks; ++k)
      for (int a = 0; a < 2; ++a)
        if (endsHost(k)[a] < numOwned)
          add(endsHost(k)[a], 2 * k + a);
  });
  // On the device (the host arrays themselves where the device is the host: no second copy).
  using HostInts =
      Kokkos::View<const int*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
  const auto incidenceStart = Kokkos::create_mirror_view_and_copy(
      DeviceType::memory_space(), HostInts(incidenceRows.start.data(), incidenceRows.start.size()));
  const auto incidence = Kokkos::create_mirror_view_and_copy(
      DeviceType::memory_space(), HostInts(incidenceRows.value.data(), incidenceRows.value.size()));
  // The lumped mass (m, J) per local node.
  const auto& localNodes = layout.localNodes();
  Kokkos::View<double* [2], DeviceType> cellMass("lumped mass", localNodes.size());
  {
    auto massHost = Kokkos::create_mirror_view(cellMass);
    for (std::size_t i = 0; i < localNodes.size(); ++i) {
      massHost(i, 0) = lattice.mass[localNodes[i]];
      massHost(i, 1) = lattice.rotaryInertia[localNodes[i]];
    }
    Kokkos::deep_copy(cellMass, massHost);
  }
  const auto ends = links.ends;
  const auto sections = links.sections;
  const auto constrained = constraints.localFlags();
  double bound = 0.0;
  Kokkos::parallel_reduce(
      "initial stiffness Gershgorin bound", Kokkos::RangePolicy<ExecutionSpace>(0, numOwned),
      KOKKOS_LAMBDA(const int node, double& largest) {
        auto mass = [&](int n, int dof) { return cellMass(n, dof == 2 ? 1 : 0); };
        double block[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        double coupling[3] = {0.0, 0.0, 0.0};
        for (int e = incidenceStart(node); e < incidenceStart(node + 1); ++e) {
          const int k = incidence(e) / 2, a = incidence(e) % 2;
          const int other = ends(k)[1 - a];
          const double undeformed[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
          double force[6], stiffness[36];
          linkForceAndTangent(sections(k), undeformed, force, stiffness);
          for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c)
              block[3 * r + c] += stiffness[6 * (3 * a + r) + 3 * a + c];
            double sum = 0.0;
            for (int c = 0; c < 3; ++c)
              if (!constrained(3 * other + c))
                sum += Kokkos::Experimental::fabs(stiffness[6 * (3 * a + r) + 3 * (1 - a) + c]) /
                       Kokkos::Experimental::sqrt(mass(node, r) * mass(other, c));
            coupling[r] += sum;
          }
        }
        for (int r = 0; r < 3; ++r) {
          if (constrained(3 * node + r))
            continue;
          double sum = coupling[r];
          for (int c = 0; c < 3; ++c)
            if (!constrained(3 * node + c))
              sum += Kokkos::Experimental::fabs(block[3 * r + c]) /
                     Kokkos::Experimental::sqrt(mass(node, r) * mass(node, c));
          if (sum > largest)
            largest = sum;
        }
      },
      Kokkos::Max<double>(bound));
  double global = 0.0;
  Teuchos::reduceAll(*layout.comm(), Teuchos::REDUCE_MAX, 1, &bound, &global);
  return global;
}

} // namespace fracsim
