#pragma once
// sensors.csv: the sensors of Output/Sensors (support reactions, material points, openings,
// cracks) at every tracked output step. Each rank gives what its own nodes and supports hold;
// rank 0 writes the row. No Trilinos.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/io/histories.hpp"

#include <mpi.h>

#include <memory>
#include <string>
#include <vector>

namespace fracsim {

struct SensorSettings;
struct StepState;

/// The motion of a material point carried rigidly by its cell [m, m, rad].
struct PointMotion {
  double u = 0.0;
  double v = 0.0;
  double psi = 0.0;
};

/// The motion of reference point `point` of the cell with reference nucleus `nucleus`,
/// displacement (u, v) [m] and rotation psi [rad]: u + (R(psi) - I)(point - nucleus), and psi.
PointMotion materialPointMotion(const Point2& nucleus, const Point2& point, double u, double v,
                                double psi);

/// |D + d| - |D|, the change of the distance between two points at reference separation
/// D = (dx, dy) whose relative displacement is d = (du, dv) [m], written as
/// (2 D.d + d.d) / (|D + d| + |D|) so that a small change keeps its digits.
double distanceChange(double dx, double dy, double du, double dv);

/// The owned rows (3 per owned node: u, v, psi) whose reactions a Reaction sensor sums: the dofs
/// its condition prescribes at the nodes this rank owns (`ownedPosition`), ascending.
std::vector<int> reactionSensorRows(const SensorSettings& sensor,
                                    const std::vector<int>& ownedPosition);

/// Adds the reactions at `sensorRows` (from reactionSensorRows()) to sum[0..3) (fx, fy, m),
/// given the reactions `reaction` at the ascending owned rows `supportRows` [N, N, N m].
void addReactions(const std::vector<int>& sensorRows, const std::vector<int>& supportRows,
                  const double* reaction, double* sum);

/// The values of the Cracks columns: broken links, their summed facet length [m] and the largest
/// opening across a broken facet [m] (0 when none is broken).
struct CrackSummary {
  double broken = 0.0;
  double length = 0.0;
  double maxOpening = 0.0;
};

/// sensors.csv of one run: `time` and every sensor's three columns, one row per tracked step.
class SensorHistory {
public:
  /// The sensors of `sensors` (which must outlive it) on this rank's owned nodes
  /// (`ownedPosition`: each global node's place among them, or -1); rank 0 writes `path`, with
  /// a load_factor column after time when `loadFactorColumn`. Collective calls.
  SensorHistory(const std::string& path, const std::vector<SensorSettings>& sensors,
                bool loadFactorColumn, const Lattice& lattice,
                const std::vector<int>& ownedPosition, MPI_Comm comm);
  ~SensorHistory();
  SensorHistory(const SensorHistory&) = delete;
  SensorHistory& operator=(const SensorHistory&) = delete;

  /// The header line: "time," ("time,load_factor," with `loadFactorColumn`) and the columns of
  /// sensorColumns().
  static std::string header(const std::vector<SensorSettings>& sensors, bool loadFactorColumn);

  /// Takes the owned positions given at construction as they are now (a repartition changed
  /// them).
  void repartition();

  /// Appends the row of one step (collective).
  void write(const StepState& state);

  /// Continues the sensors.csv of the run a restart continues, `previous`, up to time `until`
  /// [s] at the tracked steps (every `period` seconds); InputError when it is missing or has
  /// other columns (the deck's sensors are not those of that run).
  void continueFrom(const std::string& previous, double until, double period);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace fracsim
