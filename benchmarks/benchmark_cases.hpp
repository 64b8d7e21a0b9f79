#pragma once
// What several benchmarks share: the Voronoi block they measure on, and a cache of the cases
// they prepare once per size.

#include "fracsim/geometry/tessellation.hpp"

#include <cmath>
#include <map>
#include <memory>

namespace fracsim::benchmarks {

/// The cell size of the benchmark lattices [m].
constexpr double kCellSize = 0.002;

/// A 2:1 Voronoi block of about `cells` cells of kCellSize (0.1 m thick, 2400 kg/m^3), with the
/// same nuclei on every rank.
inline Lattice voronoiBlock(int cells) {
  const double height = kCellSize * std::sqrt(cells / 2.0);
  const Box box{0.0, 0.0, 2.0 * height, height};
  Lattice lattice = clippedVoronoi(randomNuclei(box, kCellSize, 0.5 * kCellSize, 1), box);
  completeLattice(lattice, 0.1, 2400.0, false);
  return lattice;
}

/// Cases built on first use for each size, so that their set-up is not timed; clear() them
/// before Kokkos is finalised.
template <class Case> class CaseCache {
public:
  /// The case of about `cells` cells.
  Case& operator()(int cells) {
    auto& slot = cases_[cells];
    if (!slot)
      slot = std::make_unique<Case>(cells);
    return *slot;
  }
  /// Drops every case.
  void clear() { cases_.clear(); }

private:
  std::map<int, std::unique_ptr<Case>> cases_;
};

} // namespace fracsim::benchmarks
