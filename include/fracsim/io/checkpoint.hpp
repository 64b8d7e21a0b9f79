#pragma once
// Checkpoints: the complete state of a dynamic run after a step, in global numbering (so a run may
// restart on another number of ranks), in an HDF5 file written atomically (a temporary file, then a
// rename). `fracsim --restart=FILE` continues from one.

#include "fracsim/io/deck_fingerprint.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fracsim {

/// The state a dynamic run needs to go on as if it had not stopped (exactly for central
/// differences, to the Newton tolerance for the implicit schemes).
struct Checkpoint {
  std::string scheme = "Central Difference"; ///< the Time Integrator/Type that wrote it
  int step = 0;                              ///< steps taken
  int steps = 0;                             ///< steps of the whole run
  double time = 0.0;                         ///< t after `step` steps [s]
  double dt = 0.0;                           ///< the run's time step [s]
  int numNodes = 0;                          ///< of the lattice the state belongs to
  int numLinks = 0;
  std::vector<double> displacement; ///< d_n, 3 per node [m, m, rad]
  std::vector<double> halfVelocity; ///< central differences: v_{n+1/2}, 3 per node
  std::vector<double> external;     ///< central differences: F_ext(t_n), 3 per node
  std::vector<double> reaction;     ///< central differences: support reactions at t_n
  std::vector<double> velocity;     ///< implicit schemes: v_n, 3 per node
  std::vector<double> acceleration; ///< Newmark and HHT-alpha: a_n, 3 per node
  std::vector<char> linkBroken;     ///< per link
  std::vector<double> breakTime;    ///< per link [s]
  double fractureEnergy = 0.0;      ///< [J]
  double externalWork = 0.0, damping = 0.0, numerical = 0.0; ///< energy accumulators [J]
  double initialEnergy = 0.0;                                ///< what the lattice held at t = 0 [J]
  double startUpError = 0.0;                                 ///< the balance error after step 1 [J]
  std::vector<std::uint64_t> slipPairs; ///< contact pairs with a committed friction slip
  std::vector<double> slips;            ///< their slips [m]
  double contactPotential = 0.0, contactDissipated = 0.0; ///< committed contact energies [J]
  std::vector<ListFingerprint> deckFingerprint; ///< of the deck that wrote it (deckFingerprint)
};

/// Writes `checkpoint` to `path` (one process: rank 0), through `path`.tmp and a rename, so
/// that a crash while writing leaves the previous checkpoint whole. Every dataset carries the
/// FNV-1a checksum of its values (an attribute "fnv1a64").
void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);

/// Reads a checkpoint; InputError naming the file when it cannot be read or is not one, and
/// naming the dataset when its values do not match its checksum (or it carries none).
Checkpoint readCheckpoint(const std::string& path);

/// `vector` of `checkpoint` (named `name` in the file), which the restarting scheme needs;
/// InputError naming --restart when the checkpoint does not hold it.
const std::vector<double>& requiredState(const Checkpoint& checkpoint,
                                         const std::vector<double>& vector, const char* name);

} // namespace fracsim
