#pragma once
// Which links are broken, since when, and the energy they took with them (docs/model.md,
// "Fracture"), shared by every scheme of a run.

#include "fracsim/parallel/link_system.hpp"
#include "fracsim/physics/fracture.hpp"

#include <vector>

namespace fracsim {

/// The fracture state of a run: thresholds, broken flags, break times and fracture energy.
class FractureState {
public:
  /// Draws the thresholds (or takes those of File geometry) and gives them to `system`.
  FractureState(const FractureParameters& parameters, const Lattice& lattice, LinkSystem& system);

  /// Whether Fracture/Enabled is on.
  bool enabled() const { return enabled_; }

  /// Breaks the intact links that violate the criterion at d, most critical first, at most
  /// `cap` of them (cap <= 0: all), at time t; with `bookEnergy`, books their stored energy at d
  /// as fracture dissipation. Returns how many broke (the same on every rank; collective).
  int breakLinks(const Vector& d, double t, int cap, bool bookEnergy = true);

  /// The same for the failures LinkSystem::internalForceCheckingFracture found (collective).
  int breakFound(double t, int cap, bool bookEnergy);

  /// Books fracture dissipation measured by the caller: implicit schemes re-solve a step
  /// without the broken links, so what the links take with them is their energy at the start
  /// of the step, W_n(with them) - W_n(without them).
  void addEnergy(double energy) { energy_ += energy; }

  /// One flag per global link.
  const std::vector<char>& broken() const { return broken_; }
  /// Break time per global link (0 for intact links) [s], made on demand for the outputs and
  /// the checkpoint: a run keeps one per broken link only.
  std::vector<double> breakTime() const;
  /// Energy stored in the links when they broke [J].
  double energy() const { return energy_; }
  /// Takes back a checkpointed state: broken flags, break times and fracture energy.
  void restore(const std::vector<char>& broken, const std::vector<double>& breakTime,
               double energy);
  /// The cap of breaks before a re-solve (implicit and static schemes).
  int maxBreaksPerSolve() const { return maxBreaksPerSolve_; }

private:
  /// Breaks the first `cap` of `failures` (all when cap <= 0) at time t.
  int apply(const std::vector<LinkSystem::Failure>& failures, double t, int cap, bool bookEnergy);

  LinkSystem& system_;
  bool enabled_ = false;
  int maxBreaksPerSolve_ = 1;
  /// When a link broke.
  struct Break {
    int link;
    double time;
  };
  std::vector<char> broken_;
  std::vector<Break> breaks_; ///< in the order the links broke
  double energy_ = 0.0;
};

} // namespace fracsim
