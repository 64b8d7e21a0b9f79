#pragma once
// The CSV outputs of docs/outputs.md: energy.csv, tracked.csv and links.csv. Their columns are part
// of the contract. Only the rank given `active = true` writes (rank 0 by convention).

#include "fracsim/geometry/lattice.hpp"

#include <fstream>
#include <string>
#include <vector>

namespace fracsim {

/// Whether an output at time t of the run a restart continues is one of its output steps up to
/// the restart time `until`: t <= until and, with a period, t a multiple of it (the extra row
/// a stopped run wrote at its last step is not) [s].
bool isContinuedOutput(double t, double until, double period);

/// A CSV file written row by row and flushed after each row, so that a crash loses no row.
class CsvFile {
public:
  /// Opens `path` and writes `header`; nothing happens on an inactive rank.
  CsvFile(const std::string& path, const std::string& header, bool active);
  /// Appends a row of numbers written with 17 significant digits.
  void row(const std::vector<double>& values);
  /// Appends the rows of the CSV file `previous` (same columns) up to time `until` (first
  /// column) [s] whose time is a multiple of `period` [s] (0: every row): a restarted run
  /// continues the history of the run it restarts, without the extra row a stopped run wrote.
  /// Returns the first row copied (empty when none).
  std::vector<double> copyRows(const std::string& previous, double until, double period);

private:
  std::ofstream out_;
  bool active_;
};

/// The energy terms of one output step [J] (docs/model.md, "Energy accounting").
struct EnergyTerms {
  double kinetic = 0.0;
  double stored = 0.0;
  double contact = 0.0;
  double externalWork = 0.0; ///< integrated power of loads and prescribed motions
  double damping = 0.0;      ///< dissipated by Rayleigh damping
  double fracture = 0.0;     ///< stored in links when they broke
  double numerical = 0.0;    ///< dissipated by the integrator itself

  /// What the lattice holds: kinetic + stored + contact [J].
  double held() const { return kinetic + stored + contact; }
  /// What no term explains, given the energy E0 held at t = 0: held + damping + fracture +
  /// numerical - external work - E0 [J].
  double balanceError(double initialEnergy) const {
    return held() + damping + fracture + numerical - externalWork - initialEnergy;
  }
};

/// energy.csv: time,kinetic,stored,contact,external_work,damping,fracture,numerical,balance_error.
class EnergyHistory {
public:
  EnergyHistory(const std::string& path, bool active);
  /// Appends a row with its EnergyTerms::balanceError, E0 being what the first row held.
  void write(double time, const EnergyTerms& terms);
  /// Continues the energy.csv of the run a restart continues, up to time `until`: its rows, and
  /// its first row's energy as E0 of the balance.
  void continueFrom(const std::string& previous, double until, double period);

private:
  CsvFile file_;
  bool first_ = true;
  double initialEnergy_ = 0.0;
};

/// tracked.csv: time,node,u,v,psi, one row per tracked node per output step.
class TrackedHistory {
public:
  TrackedHistory(const std::string& path, bool active);
  /// Appends the row of one node.
  void write(double time, int node, double u, double v, double psi);
  /// Continues the tracked.csv of the run a restart continues, up to time `until` [s].
  void continueFrom(const std::string& previous, double until, double period) {
    file_.copyRows(previous, until, period);
  }

private:
  CsvFile file_;
};

/// links.csv at the end of a run: i,j,broken,break_time ("nan" for links that did not break).
void writeLinkStates(const std::string& path, const Lattice& lattice,
                     const std::vector<int>& broken, const std::vector<double>& breakTime);

} // namespace fracsim
