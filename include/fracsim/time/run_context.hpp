#pragma once
// What a run's time loop and its stepper work on: the resolved parts of the deck, the link
// system, the outputs, and the state the steps advance.

#include "fracsim/io/deck_fingerprint.hpp"
#include "fracsim/io/histories.hpp"
#include "fracsim/parallel/tpetra_types.hpp"

#include <iosfwd>
#include <memory>
#include <vector>

namespace fracsim {

struct Checkpoint;
struct Conditions;
struct Lattice;
struct OutputSettings;
struct RebalanceSettings;
struct TimeSettings;
class FractureState;
class LinkSystem;
class Progress;
class RunOutput;

/// The run a time loop drives.
struct RunContext {
  const TimeSettings& time;
  const Lattice& lattice;
  const Conditions& conditions;
  const OutputSettings& output;
  LinkSystem& system;
  RunOutput& outputs;
  FractureState& fracture; ///< broken links; schemes break links through it
  std::ostream& log;       ///< what the run does, line by line (rank 0 writes)
  Progress& progress;      ///< steps taken, on standard error
  /// The state to continue from (--restart, or a repartition), or null; the loop drops it once
  /// taken (it holds the whole lattice's state on every rank).
  std::unique_ptr<const Checkpoint> restart;
  /// What in the deck defines the state, written into every checkpoint (deckFingerprint).
  std::vector<ListFingerprint> deckFingerprint;
  /// When the run repartitions its cells (null: never).
  const RebalanceSettings* rebalancing = nullptr;
  /// Whether `restart` is this run's own state on its previous partition (a repartition): the
  /// run goes on without announcing its plan again.
  bool repartitioned = false;
  /// Steps taken in sub-steps before a repartition, which the run's summary counts too.
  int earlierCutSteps = 0;
};

/// The state of the owned dofs that every scheme advances and the time loop writes, checks and
/// checkpoints.
struct MotionState {
  /// Zero displacement, velocity and acceleration on the owned dofs of `system`.
  explicit MotionState(LinkSystem& system);

  Vector displacement; ///< d: u, v, psi per owned node [m, m, rad]
  Vector velocity;     ///< v; not written when atRest
  /// a; central differences, which need no acceleration after their first half step, keep
  /// v_{n+1/2} here instead (one vector fewer).
  Vector acceleration;
  Vector internalForce; ///< F_int(d), with contact [N, N, N m]
  /// The owned rows boundary conditions prescribe, ascending (set by the scheme).
  std::vector<int> supportRows;
  /// The force the supports apply to the lattice at supportRows [N, N, N m]: R = M a + C v +
  /// F_int - F_ext in dynamic schemes, F_int - F_ext in Static (docs/outputs.md, sensors.csv).
  std::vector<double> supportReaction;
  /// The energy terms the scheme accumulates; fracture and contact live in their owners
  /// (TimeLoop::currentEnergy() has them all).
  EnergyTerms energy;
  bool atRest = false; ///< a static run: no velocity in the outputs
  /// The factor of the deck's loads and prescribed motions a controlled static run found.
  double loadFactor = 1.0;
};

} // namespace fracsim
