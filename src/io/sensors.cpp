#include "fracsim/io/sensors.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/io/run_output.hpp"
#include "fracsim/io/sensor_settings.hpp"
#include "fracsim/physics/rigid_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace fracsim {

PointMotion materialPointMotion(const Point2& nucleus, const Point2& point, double u, double v,
                                double psi) {
  const Point2 d = vertexDisplacement(nucleus, point, u, v, std::cos(psi), std::sin(psi));
  return {d.x, d.y, psi};
}

double distanceChange(double dx, double dy, double du, double dv) {
  const double reference = std::hypot(dx, dy);
  const double current = std::hypot(dx + du, dy + dv);
  const double sum = reference + current;
  if (sum == 0.0)
    return 0.0;
  return (2.0 * (dx * du + dy * dv) + (du * du + dv * dv)) / sum;
}

std::vector<int> reactionSensorRows(const SensorSettings& sensor,
                                    const std::vector<int>& ownedPosition) {
  std::vector<int> rows;
  for (int node : sensor.nodes)
    if (const int position = ownedPosition[static_cast<std::size_t>(node)]; position >= 0)
      for (int d = 0; d < 3; ++d)
        if (sensor.dofs[static_cast<std::size_t>(d)])
          rows.push_back(3 * position + d);
  std::sort(rows.begin(), rows.end());
  return rows;
}

void addReactions(const std::vector<int>& sensorRows, const std::vector<int>& supportRows,
                  const double* reaction, double* sum) {
  for (int row : sensorRows) {
    const auto slot = std::lower_bound(supportRows.begin(), supportRows.end(), row);
    if (slot != supportRows.end() && *slot == row)
      sum[row % 3] += reaction[slot - supportRows.begin()];
  }
}

namespace {

/// The ids of the links `flags` marks, ascending, into `ids`. Eight flags at a time: most links
/// are intact, and a flag by flag scan of 3e5 links was most of a sensor row's cost.
void brokenLinks(const std::vector<char>& flags, std::vector<int>& ids) {
  const std::size_t count = flags.size();
  std::size_t k = 0;
  for (; k + 8 <= count; k += 8) {
    std::uint64_t word = 0;
    std::memcpy(&word, flags.data() + k, sizeof word);
    if (word == 0)
      continue;
    for (std::size_t j = k; j < k + 8; ++j)
      if (flags[j])
        ids.push_back(static_cast<int>(j));
  }
  for (; k < count; ++k)
    if (flags[k])
      ids.push_back(static_cast<int>(k));
}

} // namespace

struct SensorHistory::Impl {
  const std::vector<SensorSettings>& sensors;
  const Lattice& lattice;
  const std::vector<int>& ownedPosition;
  MPI_Comm comm;
  int rank = 0;
  CsvFile file;
  bool loadFactorColumn = false; ///< whether a load_factor column follows time
  /// Per sensor, the owned rows (3 per owned node: u v psi) of a Reaction's nodes and dofs.
  std::vector<std::vector<int>> reactionRows;
  /// Per sensor, where its first gathered value sits in the buffer (3 per Reaction, 3 per
  /// point of a Displacement or an Opening; none for Cracks).
  std::vector<std::size_t> offset;
  std::size_t fixedValues = 0; ///< the buffer's values before the broken links' nodes
  bool cracks = false;         ///< whether any sensor is a Cracks one
  std::vector<int> broken;     ///< the broken links of the step, ascending
  std::vector<double> buffer;  ///< what the ranks sum into rank 0

  Impl(const std::string& path, const std::vector<SensorSettings>& s, bool factor, const Lattice& l,
       const std::vector<int>& positions, MPI_Comm c, int r)
      : sensors(s), lattice(l), ownedPosition(positions), comm(c), rank(r),
        file(path, SensorHistory::header(s, factor), r == 0), loadFactorColumn(factor),
        reactionRows(s.size()) {
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      const SensorSettings& sensor = sensors[k];
      offset.push_back(fixedValues);
      switch (sensor.type) {
      case SensorType::Reaction:
      case SensorType::Displacement:
        fixedValues += 3;
        break;
      case SensorType::Opening:
        fixedValues += 6;
        break;
      case SensorType::Cracks:
        cracks = true;
        break;
      }
    }
    findReactionRows();
  }

  /// The owned rows of every Reaction sensor, from ownedPosition.
  void findReactionRows() {
    for (std::size_t k = 0; k < sensors.size(); ++k)
      if (sensors[k].type == SensorType::Reaction)
        reactionRows[k] = reactionSensorRows(sensors[k], ownedPosition);
  }

  /// Adds the displacement u, v, psi of `node` at buffer[at..at+3) when this rank owns it.
  void addNode(const double* displacement, int node, std::size_t at) {
    const int position = ownedPosition[node];
    if (position < 0 || displacement == nullptr)
      return;
    for (int d = 0; d < 3; ++d)
      buffer[at + d] += displacement[3 * static_cast<std::size_t>(position) + d];
  }

  /// The motion of point `k` of `sensor` from the gathered values of its cell.
  PointMotion pointMotion(const SensorSettings& sensor, int k, std::size_t at) const {
    return materialPointMotion(lattice.nucleus[sensor.cells[k]], sensor.points[k], buffer[at],
                               buffer[at + 1], buffer[at + 2]);
  }

  /// The Cracks columns from the gathered displacements of the broken links' nodes, in link
  /// order: the same sums on any number of ranks.
  CrackSummary crackSummary() const {
    CrackSummary summary;
    bool first = true;
    for (std::size_t b = 0; b < broken.size(); ++b) {
      const int k = broken[b];
      const double* d = buffer.data() + fixedValues + 6 * b;
      const FacetSeparation separation = facetSeparation(lattice.nucleus[lattice.linkNode1[k]],
                                                         lattice.nucleus[lattice.linkNode2[k]],
                                                         d[0], d[1], d[2], d[3], d[4], d[5]);
      summary.broken += 1.0;
      summary.length += lattice.facetLength[k];
      summary.maxOpening =
          first ? separation.opening : std::max(summary.maxOpening, separation.opening);
      first = false;
    }
    return summary;
  }
};

SensorHistory::SensorHistory(const std::string& path, const std::vector<SensorSettings>& sensors,
                             bool loadFactorColumn, const Lattice& lattice,
                             const std::vector<int>& ownedPosition, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  impl_ =
      std::make_unique<Impl>(path, sensors, loadFactorColumn, lattice, ownedPosition, comm, rank);
}

SensorHistory::~SensorHistory() = default;

std::string SensorHistory::header(const std::vector<SensorSettings>& sensors,
                                  bool loadFactorColumn) {
  std::string line = loadFactorColumn ? "time,load_factor" : "time";
  for (const auto& column : sensorColumns(sensors))
    line += "," + column;
  return line;
}

void SensorHistory::repartition() {
  impl_->findReactionRows();
}

void SensorHistory::write(const StepState& state) {
  Impl& s = *impl_;
  s.broken.clear();
  if (s.cracks && state.linkBroken != nullptr)
    brokenLinks(*state.linkBroken, s.broken);
  s.buffer.assign(s.fixedValues + 6 * s.broken.size(), 0.0);
  // What this rank owns: its supports' reactions, the displacements of its cells.
  for (std::size_t k = 0; k < s.sensors.size(); ++k) {
    const SensorSettings& sensor = s.sensors[k];
    const std::size_t at = s.offset[k];
    switch (sensor.type) {
    case SensorType::Reaction:
      if (state.reactionRows != nullptr && state.reaction != nullptr)
        addReactions(s.reactionRows[k], *state.reactionRows, state.reaction, &s.buffer[at]);
      break;
    case SensorType::Displacement:
      s.addNode(state.displacement, sensor.cells[0], at);
      break;
    case SensorType::Opening:
      s.addNode(state.displacement, sensor.cells[0], at);
      s.addNode(state.displacement, sensor.cells[1], at + 3);
      break;
    case SensorType::Cracks:
      break;
    }
  }
  for (std::size_t b = 0; b < s.broken.size(); ++b) {
    const int k = s.broken[b];
    s.addNode(state.displacement, s.lattice.linkNode1[k], s.fixedValues + 6 * b);
    s.addNode(state.displacement, s.lattice.linkNode2[k], s.fixedValues + 6 * b + 3);
  }
  // Every value but the reactions comes from one rank: the sum is exact.
  const int count = static_cast<int>(s.buffer.size());
  if (s.rank == 0)
    MPI_Reduce(MPI_IN_PLACE, s.buffer.data(), count, MPI_DOUBLE, MPI_SUM, 0, s.comm);
  else
    MPI_Reduce(s.buffer.data(), nullptr, count, MPI_DOUBLE, MPI_SUM, 0, s.comm);
  if (s.rank != 0)
    return;
  std::vector<double> row{state.time};
  row.reserve(2 + 3 * s.sensors.size());
  if (s.loadFactorColumn)
    row.push_back(state.loadFactor);
  for (std::size_t k = 0; k < s.sensors.size(); ++k) {
    const SensorSettings& sensor = s.sensors[k];
    const std::size_t at = s.offset[k];
    switch (sensor.type) {
    case SensorType::Reaction:
      row.insert(row.end(), {s.buffer[at], s.buffer[at + 1], s.buffer[at + 2]});
      break;
    case SensorType::Displacement: {
      const PointMotion motion = s.pointMotion(sensor, 0, at);
      row.insert(row.end(), {motion.u, motion.v, motion.psi});
      break;
    }
    case SensorType::Opening: {
      const PointMotion a = s.pointMotion(sensor, 0, at), b = s.pointMotion(sensor, 1, at + 3);
      const double du = b.u - a.u, dv = b.v - a.v;
      const Point2 &pa = sensor.points[0], &pb = sensor.points[1];
      row.insert(row.end(), {du, dv, distanceChange(pb.x - pa.x, pb.y - pa.y, du, dv)});
      break;
    }
    case SensorType::Cracks: {
      const CrackSummary summary = s.crackSummary();
      row.insert(row.end(), {summary.broken, summary.length, summary.maxOpening});
      break;
    }
    }
  }
  s.file.row(row);
}

void SensorHistory::continueFrom(const std::string& previous, double until, double period) {
  Impl& s = *impl_;
  // Every rank reads the header, so that every rank refuses a mismatch together.
  std::ifstream in(previous);
  std::string line;
  if (!in || !std::getline(in, line) || line != header(s.sensors, s.loadFactorColumn))
    throw InputError("--restart: the run continued wrote no sensors.csv with the columns of this "
                     "deck's Output/Sensors (" +
                     header(s.sensors, s.loadFactorColumn) +
                     "); a restart keeps the sensors of the run it continues");
  s.file.copyRows(previous, until, period);
}

} // namespace fracsim
