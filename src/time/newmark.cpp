// Time Integrator/Type = Newmark (paper eqs. 10-11): beta = 1/4, gamma = 1/2 by default (the
// trapezoidal rule, no numerical dissipation).

#include "fracsim/app/simulation.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/registry.hpp"
#include "newmark_family.hpp"

namespace fracsim {

namespace {

/// Newmark's implicit scheme.
class Newmark : public Integrator {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Newmark");
    declareDouble(list, "beta", 0.25, "Newmark beta (1/4: trapezoidal rule) [-]",
                  {0.0, 0.5, true, false});
    declareDouble(list, "gamma", 0.5, "Newmark gamma (1/2: no numerical damping) [-]",
                  closed(0.0, 1.0));
    return list;
  }

  void run(IntegratorContext& context) override {
    const auto& list = context.model.deck.sublist("Time Integrator").sublist("Newmark");
    runNewmarkFamily(context, {0.0, list.get<double>("beta"), list.get<double>("gamma")},
                     "Newmark");
  }
};

const Registrar<Integrator, Newmark> registrar("Newmark");

} // namespace

} // namespace fracsim
