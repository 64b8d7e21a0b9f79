// Time Integrator/Type = Central Difference: the explicit leapfrog of MODEL.md section 5 with the
// lumped mass (m, m, J):
//   v_{n+1/2} = v_{n-1/2} + dt M^-1 (F_ext(t_n) - F_int(d_n) - C v_{n-1/2}),
//   d_{n+1} = d_n + dt v_{n+1/2},
// started by a half step v_{1/2} = v_0 + dt/2 M^-1 (F_ext(0) - F_int(d_0) - C v_0). Prescribed
// dofs follow their values; their velocity is the difference quotient. Outputs carry
// v_n = (v_{n-1/2} + v_{n+1/2}) / 2, and the kinetic energy 1/2 v_{n-1/2}' M v_{n+1/2}.

#include "fracsim/app/simulation.hpp"
#include "fracsim/input_error.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/io/progress.hpp"
#include "fracsim/io/run_output.hpp"
#include "fracsim/io/run_times.hpp"
#include "fracsim/registry.hpp"
#include "fracsim/time/dynamic_state.hpp"
#include "fracsim/time/fracture_state.hpp"

#include <cmath>
#include <ostream>
#include <sstream>

namespace fracsim {

namespace {

/// The explicit central-difference scheme.
class CentralDifference : public Integrator {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Central Difference");
    declareDouble(list, "Time Step Fraction", 0.0,
                  "When > 0, the step is this fraction of the critical step 2 / omega_max "
                  "(omega_max bounded from above by Gershgorin on M^-1/2 K0 M^-1/2) and Time "
                  "Step is ignored; 0 uses Time Step, which must not exceed the critical step",
                  closed(0.0, 1.0));
    return list;
  }

  void run(IntegratorContext& c) override {
    DynamicState s(c);
    const Model& model = c.model;
    const bool root = c.system.comm()->getRank() == 0;
    const double critical = s.criticalTimeStep();
    const double fraction = model.deck.sublist("Time Integrator")
                                .sublist("Central Difference")
                                .get<double>("Time Step Fraction");
    double dt = fraction > 0.0 ? fraction * critical : model.time.timeStep;
    if (dt > critical) {
      std::ostringstream message;
      message.precision(6);
      message << "fracsim/Time Integrator/Time Step: " << dt
              << " s exceeds the critical step of central differences, " << critical
              << " s (2 / omega_max for the lumped mass and the initial stiffness); use at most "
              << critical << " s or set Central Difference/Time Step Fraction";
      throw InputError(message.str());
    }
    const int steps = DynamicState::stepsFor(model.time.finalTime, dt);
    dt = model.time.finalTime / steps;
    if (root)
      c.log << "fracsim: central difference, " << steps << " steps of " << dt
            << " s (critical step " << critical << " s)\n";
    run(s, dt, steps);
  }

  /// Runs `steps` steps of dt from the state at t = 0 (exposed for the tests through the deck).
  static void run(DynamicState& s, double dt, int steps) {
    IntegratorContext& c = s.context;
    const auto& map = c.system.ownedMap();
    // Every vector of the loop is allocated here, once.
    Vector internal(map), external(map), damping(map), prescribed(map), halfVelocity(map),
        nextExternal(map), previousHalf(map), reaction(map), nextReaction(map), increment(map),
        accelerationNext(map), meanExternal(map), meanReaction(map), prescribedAhead(map),
        momentum(map);

    s.energy.stored = c.system.internalForce(s.d, internal);
    c.system.commitContact();
    s.externalForce(0.0, external);
    s.dampingForce(s.v, damping);
    // a_0 = M^-1 (F_ext - F_int - C v) at the free dofs.
    auto acceleration = [&](const Vector& ext, const Vector& in, const Vector& damp, Vector& out) {
      out.update(1.0, ext, -1.0, in, 0.0);
      out.update(-1.0, damp, 1.0);
      out.elementWiseMultiply(1.0, s.inverseMass, out, 0.0);
    };
    acceleration(external, internal, damping, s.a);
    halfVelocity.update(1.0, s.v, 0.5 * dt, s.a, 0.0);
    // A restart takes the state after its step instead (the histories up to it are copied).
    int first = 0;
    if (c.restart) {
      const Checkpoint& k = *c.restart;
      first = s.restoreShared(k, dt, steps);
      c.system.scatterOwned(requiredState(k, k.halfVelocity, "half_velocity"), halfVelocity);
      c.system.scatterOwned(requiredState(k, k.external, "external_force"), external);
      c.system.scatterOwned(requiredState(k, k.reaction, "reaction"), reaction);
    } else {
      s.initialEnergy = s.currentEnergy().held();
      s.write(0, steps, 0.0, internal);
    }
    // The leapfrog's own state beside the shared one.
    auto addState = [&](Checkpoint& k) {
      k.halfVelocity = c.system.gatherGlobal(halfVelocity);
      k.external = c.system.gatherGlobal(external);
      k.reaction = c.system.gatherGlobal(reaction);
    };

    c.progress.start(steps, steps * dt);
    for (int n = first; n < steps; ++n) {
      const double next = (n + 1) * dt;
      // Displacement update; prescribed dofs take their values, their velocity the quotient.
      s.prescribedValues(next, prescribed);
      {
        const auto dv = s.d.getLocalViewHost(Tpetra::Access::ReadWrite);
        const auto hv = halfVelocity.getLocalViewHost(Tpetra::Access::ReadWrite);
        const auto pv = prescribed.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (int row : s.constrainedRows)
          hv(row, 0) = (pv(row, 0) - dv(row, 0)) / dt;
      }
      increment.update(dt, halfVelocity, 0.0);
      s.d.update(1.0, increment, 1.0);

      // Forces at t_{n+1} (and the fracture criterion in the same pass), then the next half-step
      // velocity.
      int failing = 0;
      s.energy.stored = c.fracture.enabled()
                            ? c.system.internalForceCheckingFracture(s.d, internal, failing)
                            : c.system.internalForce(s.d, internal);
      s.externalForce(next, nextExternal);
      s.dampingForce(halfVelocity, damping);
      previousHalf.update(1.0, halfVelocity, 0.0);
      acceleration(nextExternal, internal, damping, accelerationNext);
      // Links that violate the criterion break at the end of the step (all of them). What they
      // take with them is the drop of the leapfrog's energy 1/2 v_{n+1/2}' M v_{n+3/2} + W + W_c
      // that removing them causes, which books the break exactly in the scheme's own energy:
      // cells a compressed link pressed into each other now store contact energy W_c instead.
      if (failing > 0 && c.fracture.breakFound(next, 0, false) > 0) {
        auto leapfrogEnergy = [&]() {
          halfVelocity.update(1.0, previousHalf, dt, accelerationNext, 0.0);
          momentum.elementWiseMultiply(1.0, s.mass, previousHalf, 0.0);
          return 0.5 * momentum.dot(halfVelocity) + s.energy.stored + c.system.contactPotential();
        };
        const double before = leapfrogEnergy();
        s.energy.stored = c.system.internalForce(s.d, internal);
        acceleration(nextExternal, internal, damping, accelerationNext);
        c.fracture.addEnergy(before - leapfrogEnergy());
      }
      halfVelocity.update(1.0, previousHalf, dt, accelerationNext, 0.0);
      c.system.commitContact();

      // Energy terms over [t_n, t_{n+1}]: trapezoidal power of loads, damping at mid-step.
      meanExternal.update(0.5, external, 0.5, nextExternal, 0.0);
      s.energy.externalWork += meanExternal.dot(increment);
      s.energy.damping += damping.dot(increment);
      // Work of the supports on prescribed dofs: the reaction M a + F_int - F_ext there, with
      // the acceleration of the prescribed motion, (p(t_{n+2}) - 2 p(t_{n+1}) + p(t_n)) / dt^2.
      if (!s.constrainedRows.empty()) {
        s.prescribedValues(next + dt, prescribedAhead);
        nextReaction.putScalar(0.0);
        const auto r = nextReaction.getLocalViewHost(Tpetra::Access::ReadWrite);
        const auto m = s.mass.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto ahead = prescribedAhead.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto dv = s.d.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto vp = previousHalf.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto fe = nextExternal.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (int row : s.constrainedRows) {
          const double velocityAhead = (ahead(row, 0) - dv(row, 0)) / dt;
          r(row, 0) = m(row, 0) * (velocityAhead - vp(row, 0)) / dt + fi(row, 0) - fe(row, 0);
        }
      }
      meanReaction.update(0.5, reaction, 0.5, nextReaction, 0.0);
      s.energy.externalWork += meanReaction.dot(increment);
      reaction.update(1.0, nextReaction, 0.0);
      external.update(1.0, nextExternal, 0.0);

      // The leapfrog's own kinetic energy, 1/2 v_{n-1/2}' M v_{n+1/2}: with it the energy of a
      // linear lattice is conserved exactly (the mean velocity's is off by (omega dt / 2)^2).
      // Every step needs it: an instability shows first as energy from nowhere.
      momentum.elementWiseMultiply(1.0, s.mass, previousHalf, 0.0);
      s.energy.kinetic = 0.5 * momentum.dot(halfVelocity);
      if (s.isFieldStep(n + 1, steps)) {
        // Velocity at t_{n+1} as the mean of the half steps around it.
        s.v.update(0.5, previousHalf, 0.5, halfVelocity, 0.0);
        s.a.update(1.0, accelerationNext, 0.0);
      }
      s.write(n + 1, steps, next, internal);
      s.stopIfUnstable("Central Difference", n + 1, steps, next, dt, internal);
      s.checkpointOrStop(n + 1, steps, next, dt, internal, addState);
      c.progress.step(n + 1, next);
    }
    c.progress.finish();
  }
};

const Registrar<Integrator, CentralDifference> registrar("Central Difference");

} // namespace

} // namespace fracsim
