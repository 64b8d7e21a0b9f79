// Time Integrator/Type = Newmark (paper eqs. 10-11): beta = 1/4, gamma = 1/2 by default (the
// trapezoidal rule, no numerical dissipation).

#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "newmark_family.hpp"

namespace fracsim {

namespace {

/// Newmark's implicit scheme.
class Newmark : public NewmarkFamily {
public:
  Newmark() : NewmarkFamily("Newmark") {}

  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Newmark");
    declareDouble(list, "beta", 0.25, "Newmark beta (1/4: trapezoidal rule) [-]",
                  {0.0, 0.5, true, false});
    declareDouble(list, "gamma", 0.5, "Newmark gamma (1/2: no numerical damping) [-]",
                  closed(0.0, 1.0));
    return list;
  }

  void readSettings(const Teuchos::ParameterList& timeIntegrator) override {
    const auto& list = timeIntegrator.sublist("Newmark");
    coefficients_ = {0.0, list.get<double>("beta"), list.get<double>("gamma")};
  }
};

const Registrar<Stepper, Newmark> registrar("Newmark");

} // namespace

} // namespace fracsim
