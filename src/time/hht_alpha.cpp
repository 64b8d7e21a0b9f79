// Time Integrator/Type = HHT-alpha (paper eqs. 12-13): alpha in [-1/3, 0],
// beta = (1 - alpha)^2 / 4, gamma = 1/2 - alpha.

#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "newmark_family.hpp"

namespace fracsim {

namespace {

/// The Hilber-Hughes-Taylor scheme.
class HhtAlpha : public NewmarkFamily {
public:
  HhtAlpha() : NewmarkFamily("HHT-alpha") {}

  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("HHT-alpha");
    declareDouble(list, "alpha", -0.1,
                  "HHT alpha; beta = (1 - alpha)^2 / 4 and gamma = 1/2 - alpha follow [-]",
                  closed(-1.0 / 3.0, 0.0));
    return list;
  }

  void readSettings(const Teuchos::ParameterList& timeIntegrator) override {
    const double alpha = timeIntegrator.sublist("HHT-alpha").get<double>("alpha");
    coefficients_ = {alpha, 0.25 * (1.0 - alpha) * (1.0 - alpha), 0.5 - alpha};
  }
};

const Registrar<Stepper, HhtAlpha> registrar("HHT-alpha");

} // namespace

} // namespace fracsim
