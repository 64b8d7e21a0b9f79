#pragma once
// The Output/Sensors list: one sublist per sensor (any name), each a Type and what that type
// measures. Resolved at set-up on the lattice and the boundary conditions, so that an output
// step only reads the state.

#include "fracsim/geometry/lattice.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace fracsim {

struct Conditions;

/// What a sensor measures (its Type).
enum class SensorType {
  Reaction,     ///< the force the supports of one boundary condition apply to the lattice
  Displacement, ///< the motion of one material point
  Opening,      ///< the relative displacement of two material points and their distance's change
  Cracks,       ///< the broken links: how many, their facet length, the widest opening
};

/// One sensor of Output/Sensors, resolved on the lattice.
struct SensorSettings {
  std::string name; ///< the sublist's name, the prefix of its columns
  SensorType type = SensorType::Cracks;
  std::vector<int> nodes;                        ///< Reaction: the condition's nodes, ascending
  std::array<bool, 3> dofs{false, false, false}; ///< Reaction: the dofs it prescribes (u v psi)
  std::array<Point2, 2> points{};                ///< Displacement: points[0]; Opening: a, b [m]
  std::array<int, 2> cells{-1, -1};              ///< the cells that contain those points
};

/// The valid Output/Sensors list (a template sublist per sensor).
Teuchos::ParameterList sensorsValidParameters();

/// The columns of sensors.csv after `time`, each "NAME:quantity", in sensor order.
std::vector<std::string> sensorColumns(const std::vector<SensorSettings>& sensors);

/// The sensors of a validated Output/Sensors list, in deck order; InputError naming the
/// parameter under `path` when a Reaction's Condition names no Boundary Conditions sublist, a
/// point lies outside the material, a type lacks its parameter or is given another type's.
std::vector<SensorSettings> readSensorSettings(const Teuchos::ParameterList& list,
                                               const Lattice& lattice, const Conditions& conditions,
                                               const std::string& path);

} // namespace fracsim
