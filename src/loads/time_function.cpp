#include "fracsim/loads/time_function.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"

#include <algorithm>

namespace fracsim {

Teuchos::ParameterList TimeFunction::validParameters() {
  Teuchos::ParameterList list("Time Function");
  declareChoice(list, "Type", "Constant", {"Constant", "Ramp", "Table", "Impulse"},
                "Constant: 1; Ramp: 0 before Start Time, rising linearly to 1 over Duration, "
                "then 1; Table: piecewise linear through (Times, Values), constant beyond; "
                "Impulse: 1 during [Start Time, Start Time + Duration), 0 otherwise");
  declareDouble(list, "Scale", 1.0, "Factor applied to every type [-]", anyNumber());
  declareDouble(list, "Start Time", 0.0, "Start of Ramp and Impulse [s]", anyNumber());
  declareDouble(list, "Duration", 1.0e-5, "Length of Ramp and Impulse [s]", positive());
  declareDoubleArray(list, "Times", {0.0, 1.0e-5},
                     kOptional + "Table abscissae, strictly increasing [s]", anyNumber(), 0,
                     ArrayShape::Increasing);
  declareDoubleArray(list, "Values", {0.0, 1.0}, kOptional + "Table ordinates, one per time [-]",
                     anyNumber());
  return list;
}

TimeFunction TimeFunction::fromParameters(const Teuchos::ParameterList& list,
                                          const std::string& path) {
  TimeFunction f;
  const auto& type = list.get<std::string>("Type");
  f.type_ = type == "Ramp"      ? Type::Ramp
            : type == "Table"   ? Type::Table
            : type == "Impulse" ? Type::Impulse
                                : Type::Constant;
  f.scale_ = list.get<double>("Scale");
  f.start_ = list.get<double>("Start Time");
  f.duration_ = list.get<double>("Duration");
  if (f.type_ == Type::Table) {
    if (!list.isParameter("Times") || !list.isParameter("Values"))
      throw InputError(path + ": Type \"Table\" needs \"Times\" and \"Values\"");
    f.times_ = doubleArray(list, "Times");
    f.values_ = doubleArray(list, "Values");
    if (f.times_.empty() || f.times_.size() != f.values_.size())
      throw InputError(path + "/Values: must have one value per time (" +
                       std::to_string(f.times_.size()) + " times, " +
                       std::to_string(f.values_.size()) + " values)");
  }
  return f;
}

double TimeFunction::operator()(double t) const {
  switch (type_) {
  case Type::Constant:
    return scale_;
  case Type::Ramp:
    return scale_ * std::clamp((t - start_) / duration_, 0.0, 1.0);
  case Type::Impulse:
    return (t >= start_ && t < start_ + duration_) ? scale_ : 0.0;
  case Type::Table: {
    if (t <= times_.front())
      return scale_ * values_.front();
    if (t >= times_.back())
      return scale_ * values_.back();
    const auto upper = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin();
    const double t0 = times_[upper - 1], t1 = times_[upper];
    const double w = (t - t0) / (t1 - t0);
    return scale_ * ((1.0 - w) * values_[upper - 1] + w * values_[upper]);
  }
  }
  return 0.0;
}

} // namespace fracsim
