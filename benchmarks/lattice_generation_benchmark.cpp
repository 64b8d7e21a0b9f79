// Lattice generation rate (cells per second): random sequential addition of the nuclei, the
// clipped Voronoi tessellation, and the sections and masses, for 1e4 and 1e5 cells; and the same
// for a notched beam, whose cells are clipped to the material.
// Serial code (no Kokkos, no MPI): every rank builds the same lattice.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/geometry/tessellation.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace fracsim;

/// A 2:1 rectangle holding about `cells` cells of size 2 mm.
Box domainFor(double cells) {
  const double cellSize = 0.002, height = cellSize * std::sqrt(cells / 2.0);
  return {0.0, 0.0, 2.0 * height, height};
}

/// Times `build` (nuclei, cells, links) and the sections and masses, counting cells.
template <class Build> void timeLattice(benchmark::State& state, Build&& build) {
  int cells = 0;
  for (auto _ : state) {
    Lattice lattice = build();
    completeLattice(lattice, 0.1, 2400.0, false);
    cells = lattice.numNodes();
    benchmark::DoNotOptimize(lattice.mass.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * cells);
  state.counters["cells"] = cells;
}

void VoronoiLattice(benchmark::State& state) {
  const Box box = domainFor(static_cast<double>(state.range(0)));
  timeLattice(state, [&] { return clippedVoronoi(randomNuclei(box, 0.002, 0.001, 1), box); });
}
BENCHMARK(VoronoiLattice)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

/// A notched three-point-bending beam 4:1 holding about `cells` cells of size 2 mm, with a
/// notch a tenth of a cell wide and half the depth deep at mid-span.
MaterialRegion notchedBeamFor(double cells) {
  const double cellSize = 0.002, depth = cellSize * std::sqrt(cells / 4.0), length = 4.0 * depth;
  const double half = 0.05 * cellSize, middle = 0.5 * length;
  return materialRegion({{{0.0, 0.0}, {length, 0.0}, {length, depth}, {0.0, depth}}, "beam"},
                        {{{{middle - half, -depth},
                           {middle + half, -depth},
                           {middle + half, 0.5 * depth},
                           {middle - half, 0.5 * depth}},
                          "notch"}});
}

void NotchedBeamLattice(benchmark::State& state) {
  const MaterialRegion beam = notchedBeamFor(static_cast<double>(state.range(0)));
  timeLattice(state, [&] { return clippedVoronoi(randomNuclei(beam, 0.002, 0.001, 1), beam); });
}
BENCHMARK(NotchedBeamLattice)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void NucleiOnly(benchmark::State& state) {
  const Box box = domainFor(static_cast<double>(state.range(0)));
  std::size_t cells = 0;
  for (auto _ : state) {
    auto nuclei = randomNuclei(box, 0.002, 0.001, 1);
    cells = nuclei.size();
    benchmark::DoNotOptimize(nuclei.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * cells));
}
BENCHMARK(NucleiOnly)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
