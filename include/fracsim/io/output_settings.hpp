#pragma once
// The Output list: where results go, how often, which nodes are tracked, and the sensors.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/io/sensor_settings.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace fracsim {

/// What a run writes and when.
struct OutputSettings {
  std::string directory;                   ///< results folder, relative to the working directory
  int interval = 100;                      ///< steps between field outputs
  int trackedInterval = 100;               ///< steps between tracked.csv rows in dynamic runs
  int checkpointInterval = 0;              ///< steps between checkpoints (0: only when stopped)
  std::vector<int> trackedNodes;           ///< node ids written to tracked.csv
  std::vector<double> snapshotTimes;       ///< times of crack-pattern pictures [s]
  std::vector<int> forceDisplacementNodes; ///< the region of force_displacement.csv (empty: none)
  double pictureMagnification = 1.0;       ///< displacement scale of the crack pictures
  double pictureCrackWidthScale = 0.0;     ///< crack line width / opening in pictures (0: uniform)
  std::vector<SensorSettings> sensors;     ///< Output/Sensors, in deck order (empty: none)
  /// A load_factor column after time in sensors.csv and force_displacement.csv (controlled
  /// static runs: Static/Control Arc Length or Sensor).
  bool loadFactorColumn = false;
};

/// The valid Output list.
Teuchos::ParameterList outputValidParameters();

/// The file of the crack picture at `time` [s]: cracks_<time in microseconds, %g>us.png.
std::string snapshotFileName(double time);

/// Refuses (InputError naming `path`/Snapshot Times) a snapshot time past `finalTime`, which
/// would never be drawn, and two times that give one file name (5.0e-6 and 5.0000001e-6).
void checkSnapshotTimes(const std::vector<double>& times, double finalTime,
                        const std::string& path);

/// A lower bound of the bytes a run of `steps` steps writes: fields.h5 (48 bytes a cell and 32
/// a link at each output step), the rows of energy.csv and tracked.csv (16 bytes a number), the
/// crack pictures (230 to 250 kB each, measured: 256 kB).
double estimatedOutputBytes(const OutputSettings& settings, double steps, int cells, int links);

/// Refuses (InputError naming `path`/Interval) a run whose estimatedOutputBytes exceed the space
/// free on the file system of `path`'s Directory (its nearest existing folder).
void checkOutputFits(const OutputSettings& settings, double steps, int cells, int links,
                     const std::string& path);

/// The settings of a validated Output list; InputError naming `path` when a tracked node does
/// not exist in `lattice` or the force-displacement region selects no cell. The sensors are
/// read apart (readSensorSettings), since they need the boundary conditions.
OutputSettings readOutputSettings(const Teuchos::ParameterList& list, const Lattice& lattice,
                                  const std::string& path);

} // namespace fracsim
