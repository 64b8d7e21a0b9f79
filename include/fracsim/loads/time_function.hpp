#pragma once
// Scalar functions of time that scale loads and prescribed motions (docs/model.md,
// "Loads and boundary conditions").

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace fracsim {

/// f(t) of one of the types Constant, Ramp, Table or Impulse, times a scale.
class TimeFunction {
public:
  enum class Type { Constant, Ramp, Table, Impulse };

  /// f(t) = 1 for all t.
  TimeFunction() = default;

  /// The function of a validated "Time Function" list; InputError naming `path` when a Table's
  /// Times and Values are missing or differ in length.
  static TimeFunction fromParameters(const Teuchos::ParameterList& list, const std::string& path);

  /// The valid "Time Function" list.
  static Teuchos::ParameterList validParameters();

  /// The value at time t [s].
  double operator()(double t) const;

private:
  Type type_ = Type::Constant;
  double scale_ = 1.0;
  double start_ = 0.0;
  double duration_ = 1.0;
  std::vector<double> times_;
  std::vector<double> values_;
};

} // namespace fracsim
