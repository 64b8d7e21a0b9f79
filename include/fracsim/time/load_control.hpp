#pragma once
// The control equations of quasi-static runs whose loads and prescribed displacements all scale
// with one load factor (Time Integrator/Static/Control, docs/model.md, "Quasi-static control"):
// a sensor component that must reach a target (indirect displacement control), or an arc
// length.

#include "fracsim/io/sensor_settings.hpp"
#include "fracsim/parallel/tpetra_types.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"

#include <mpi.h>

#include <string>
#include <vector>

namespace fracsim {

/// Which component of an Opening or Displacement sensor a control follows.
enum class SensorComponent { U, V, Psi, Du, Dv, Opening };

/// A sensor component named "NAME:component" in the deck, resolved.
struct ControlledSensor {
  SensorSettings sensor;
  SensorComponent component = SensorComponent::Opening;
};

/// The sensor component `name` ("cmod:opening") among `sensors`; InputError naming `path`
/// when no sensor has that name, or it is not an Opening or Displacement sensor, or has no such
/// component.
ControlledSensor findControlledSensor(const std::string& name,
                                      const std::vector<SensorSettings>& sensors,
                                      const std::string& path);

/// g = s(x) - target: the sensor component s must take the target value (collective: the
/// cells of the sensor's points may be owned by any rank).
class SensorControl : public ControlEquation {
public:
  /// `ownedPosition`: each global node's place among this rank's owned nodes, or -1.
  SensorControl(const ControlledSensor& sensor, const Lattice& lattice,
                const std::vector<int>& ownedPosition, MPI_Comm comm);

  /// The value the component must reach.
  void setTarget(double target) { target_ = target; }
  /// The component's value at displacement x [m or rad].
  double sensorValue(const Vector& x);

  double value(const Vector& x, double lambda) override;
  void gradient(const Vector& x, double lambda, Vector& gradient) override;
  double lambdaDerivative(const Vector& x, double lambda) override;

private:
  /// u, v, psi of the sensor's cells (six values), summed over the ranks that own them.
  void gather(const Vector& x);

  ControlledSensor sensor_;
  const Lattice& lattice_;
  const std::vector<int>& ownedPosition_;
  MPI_Comm comm_;
  double target_ = 0.0;
  double cells_[6] = {0, 0, 0, 0, 0, 0};
};

/// g = (|x - x_ref|^2 - ds^2) / (2 ds): the displacement moves by the arc length ds from the
/// reference state of the step (the last equilibrium), in the two-norm over every dof
/// (cylindrical arc length: the load factor does not enter).
class ArcLengthControl : public ControlEquation {
public:
  explicit ArcLengthControl(const Teuchos::RCP<const Map>& map);

  /// The step's reference state and arc length [m].
  void setStep(const Vector& reference, double arcLength);

  double value(const Vector& x, double lambda) override;
  void gradient(const Vector& x, double lambda, Vector& gradient) override;
  double lambdaDerivative(const Vector& x, double lambda) override;

private:
  Vector reference_;
  double arcLength_ = 1.0;
};

} // namespace fracsim
