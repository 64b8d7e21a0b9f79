#include "fracsim/time/load_control.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/io/sensors.hpp"

#include <cmath>

namespace fracsim {

ControlledSensor findControlledSensor(const std::string& name,
                                      const std::vector<SensorSettings>& sensors,
                                      const std::string& path) {
  const auto colon = name.rfind(':');
  const std::string sensorName = colon == std::string::npos ? name : name.substr(0, colon);
  const std::string component = colon == std::string::npos ? "" : name.substr(colon + 1);
  std::string known;
  for (const SensorSettings& sensor : sensors) {
    if (sensor.type == SensorType::Opening || sensor.type == SensorType::Displacement)
      known += (known.empty() ? "\"" : ", \"") + sensor.name + "\"";
    if (sensor.name != sensorName)
      continue;
    ControlledSensor controlled{sensor, SensorComponent::Opening};
    if (sensor.type == SensorType::Opening && component == "du")
      controlled.component = SensorComponent::Du;
    else if (sensor.type == SensorType::Opening && component == "dv")
      controlled.component = SensorComponent::Dv;
    else if (sensor.type == SensorType::Opening && component == "opening")
      controlled.component = SensorComponent::Opening;
    else if (sensor.type == SensorType::Displacement && component == "u")
      controlled.component = SensorComponent::U;
    else if (sensor.type == SensorType::Displacement && component == "v")
      controlled.component = SensorComponent::V;
    else if (sensor.type == SensorType::Displacement && component == "psi")
      controlled.component = SensorComponent::Psi;
    else if (sensor.type == SensorType::Opening || sensor.type == SensorType::Displacement)
      throw InputError(path + ": sensor \"" + sensorName + "\" has no component \"" + component +
                       "\" (" +
                       (sensor.type == SensorType::Opening ? "du, dv or opening" : "u, v or psi") +
                       ": write e.g. \"" + sensorName + ":" +
                       (sensor.type == SensorType::Opening ? "opening" : "v") + "\")");
    else
      throw InputError(path + ": sensor \"" + sensorName +
                       "\" is not an Opening or Displacement sensor; a control follows one of "
                       "those");
    return controlled;
  }
  throw InputError(path + ": \"" + name + "\" names no sensor of Output/Sensors" +
                   (known.empty() ? std::string(" (it has no Opening or Displacement sensor)")
                                  : " (its Opening and Displacement sensors are " + known + ")"));
}

SensorControl::SensorControl(const ControlledSensor& sensor, const Lattice& lattice,
                             const std::vector<int>& ownedPosition, MPI_Comm comm)
    : sensor_(sensor), lattice_(lattice), ownedPosition_(ownedPosition), comm_(comm) {}

void SensorControl::gather(const Vector& x) {
  const auto xv = x.getLocalViewHost(Tpetra::Access::ReadOnly);
  double mine[6] = {0, 0, 0, 0, 0, 0};
  const int points = sensor_.sensor.type == SensorType::Opening ? 2 : 1;
  for (int p = 0; p < points; ++p) {
    const int position = ownedPosition_[sensor_.sensor.cells[p]];
    if (position >= 0)
      for (int d = 0; d < 3; ++d)
        mine[3 * p + d] = xv(3 * position + d, 0);
  }
  MPI_Allreduce(mine, cells_, 6, MPI_DOUBLE, MPI_SUM, comm_);
}

namespace {

/// The displacement of reference point `point` of a cell (nucleus X, dofs q = u, v, psi) and
/// its derivative with respect to psi: d = (u, v) + (R(psi) - I)(P - X), dd/dpsi = R'(psi)(P - X).
struct PointDisplacement {
  double x, y, dxdpsi, dydpsi;
};

PointDisplacement pointDisplacement(const Point2& nucleus, const Point2& point, const double* q) {
  const PointMotion motion = materialPointMotion(nucleus, point, q[0], q[1], q[2]);
  const double rx = point.x - nucleus.x, ry = point.y - nucleus.y;
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  return {motion.u, motion.v, -s * rx - c * ry, c * rx - s * ry};
}

} // namespace

double SensorControl::sensorValue(const Vector& x) {
  gather(x);
  const SensorSettings& s = sensor_.sensor;
  const PointDisplacement a = pointDisplacement(lattice_.nucleus[s.cells[0]], s.points[0], cells_);
  switch (sensor_.component) {
  case SensorComponent::U:
    return a.x;
  case SensorComponent::V:
    return a.y;
  case SensorComponent::Psi:
    return cells_[2];
  default:
    break;
  }
  const PointDisplacement b =
      pointDisplacement(lattice_.nucleus[s.cells[1]], s.points[1], cells_ + 3);
  if (sensor_.component == SensorComponent::Du)
    return b.x - a.x;
  if (sensor_.component == SensorComponent::Dv)
    return b.y - a.y;
  return distanceChange(s.points[1].x - s.points[0].x, s.points[1].y - s.points[0].y, b.x - a.x,
                        b.y - a.y);
}

double SensorControl::value(const Vector& x, double /*lambda*/) {
  return sensorValue(x) - target_;
}

void SensorControl::gradient(const Vector& x, double /*lambda*/, Vector& gradient) {
  gather(x);
  gradient.putScalar(0.0);
  const SensorSettings& s = sensor_.sensor;
  // ds/d(u, v) of each point's displacement, then through the point's cell.
  double weight[2][2] = {{0, 0}, {0, 0}};
  switch (sensor_.component) {
  case SensorComponent::U:
    weight[0][0] = 1.0;
    break;
  case SensorComponent::V:
    weight[0][1] = 1.0;
    break;
  case SensorComponent::Du:
    weight[0][0] = -1.0;
    weight[1][0] = 1.0;
    break;
  case SensorComponent::Dv:
    weight[0][1] = -1.0;
    weight[1][1] = 1.0;
    break;
  case SensorComponent::Opening: {
    const PointDisplacement a =
        pointDisplacement(lattice_.nucleus[s.cells[0]], s.points[0], cells_);
    const PointDisplacement b =
        pointDisplacement(lattice_.nucleus[s.cells[1]], s.points[1], cells_ + 3);
    const double nx = s.points[1].x - s.points[0].x + b.x - a.x;
    const double ny = s.points[1].y - s.points[0].y + b.y - a.y;
    const double length = std::hypot(nx, ny);
    weight[0][0] = -nx / length;
    weight[0][1] = -ny / length;
    weight[1][0] = nx / length;
    weight[1][1] = ny / length;
    break;
  }
  case SensorComponent::Psi:
    break;
  }
  const auto gv = gradient.getLocalViewHost(Tpetra::Access::ReadWrite);
  const int points = s.type == SensorType::Opening ? 2 : 1;
  for (int p = 0; p < points; ++p) {
    const int position = ownedPosition_[s.cells[p]];
    if (position < 0)
      continue;
    const PointDisplacement d =
        pointDisplacement(lattice_.nucleus[s.cells[p]], s.points[p], cells_ + 3 * p);
    gv(3 * position, 0) += weight[p][0];
    gv(3 * position + 1, 0) += weight[p][1];
    gv(3 * position + 2, 0) += weight[p][0] * d.dxdpsi + weight[p][1] * d.dydpsi;
    if (sensor_.component == SensorComponent::Psi)
      gv(3 * position + 2, 0) += 1.0;
  }
}

double SensorControl::lambdaDerivative(const Vector& /*x*/, double /*lambda*/) {
  return 0.0;
}

ArcLengthControl::ArcLengthControl(const Teuchos::RCP<const Map>& map) : reference_(map) {}

void ArcLengthControl::setStep(const Vector& reference, double arcLength) {
  reference_.update(1.0, reference, 0.0);
  arcLength_ = arcLength;
}

double ArcLengthControl::value(const Vector& x, double /*lambda*/) {
  Vector step(x, Teuchos::Copy);
  step.update(-1.0, reference_, 1.0);
  const double norm = step.norm2();
  return (norm * norm - arcLength_ * arcLength_) / (2.0 * arcLength_);
}

void ArcLengthControl::gradient(const Vector& x, double /*lambda*/, Vector& gradient) {
  gradient.update(1.0 / arcLength_, x, -1.0 / arcLength_, reference_, 0.0);
}

double ArcLengthControl::lambdaDerivative(const Vector& /*x*/, double /*lambda*/) {
  return 0.0;
}

} // namespace fracsim
