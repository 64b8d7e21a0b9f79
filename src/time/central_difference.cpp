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

#include <array>
#include <cmath>
#include <memory>
#include <ostream>
#include <sstream>
#include <utility>

namespace fracsim {

namespace {

/// Where each energy term of a step sits in its sums.
struct LeapfrogSums {
  static constexpr int kKinetic = 0, kExternalWork = 1, kDampingWork = 2;
  static constexpr int kSupportWork = 3; ///< not summed by the update: the caller adds it
};

/// The external forces of the owned rows a load acts on at t_n and t_{n+1}: the other rows have
/// none, so that a lattice loaded on its edge does not carry two force vectors of every dof.
/// On the host for the supports' reactions, on the device for the velocity update.
struct RowLoads {
  using Values = Kokkos::View<double*, DeviceType>;
  const std::vector<int>& rows;        ///< the loaded rows, ascending
  Kokkos::View<int*, DeviceType> slot; ///< per owned row, its place in `rows` or -1; empty
                                       ///< without loads
  std::vector<double> now, next;       ///< F_ext(t_n), F_ext(t_{n+1}) at `rows`
  Values nowDevice, nextDevice;

  RowLoads(const DynamicState& s, int numRows)
      : rows(s.loadedRows()), slot("load slot", rows.empty() ? 0 : numRows),
        nowDevice("loads at t_n", rows.size()), nextDevice("loads at t_n+1", rows.size()) {
    if (rows.empty())
      return;
    const auto host = Kokkos::create_mirror_view(slot);
    Kokkos::deep_copy(host, -1);
    for (std::size_t i = 0; i < rows.size(); ++i)
      host(rows[i]) = static_cast<int>(i);
    Kokkos::deep_copy(slot, host);
  }
  /// F_ext(t_n) at time t (the start, or a restart's value in `now`).
  void setNow(const DynamicState& s, double t) {
    s.loadedRowForces(t, now);
    copyToDevice(now, nowDevice);
  }
  /// Copies `now` (set by a restart) to the device.
  void copyNowToDevice() { copyToDevice(now, nowDevice); }
  /// F_ext(t_{n+1}) at time t.
  void setNext(const DynamicState& s, double t) {
    s.loadedRowForces(t, next);
    copyToDevice(next, nextDevice);
  }
  /// t_{n+1} becomes t_n.
  void advance() {
    std::swap(now, next);
    std::swap(nowDevice, nextDevice);
  }

private:
  static void copyToDevice(const std::vector<double>& values, const Values& device) {
    Kokkos::deep_copy(
        device,
        Kokkos::View<const double*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>(
            values.data(), values.size()));
  }
};

/// The leapfrog's velocity update of every owned row in one pass, in place, with the energy
/// terms of the step summed on the way (a fifth of an explicit run went to separate vector
/// updates):
///   a = M^-1 (F_ext(t_{n+1}) - F_int - C v_{n+1/2}),  v_{n+3/2} = v_{n+1/2} + dt a,
/// and the sums 1/2 v_{n+1/2}' M v_{n+3/2}, mean F_ext . dd and C v . dd with dd = dt v_{n+1/2};
/// with WithMean (output steps) also the mean velocity (v_{n+1/2} + v_{n+3/2}) / 2.
/// One work item is a block of kRows rows whose sums run in registers: added to the reduction's
/// memory row by row, every store of a velocity could alias them, and the chain of loads and
/// stores through memory was most of the pass. The rows are added in the same order as one by
/// one, so the sums are bit for bit those of a row-by-row pass. On a GPU, one row per thread.
template <bool WithMean> struct LeapfrogUpdate : LeapfrogSums {
  using View = Kokkos::View<double**, Kokkos::LayoutLeft, DeviceType>;
  using ConstView = Kokkos::View<const double**, Kokkos::LayoutLeft, DeviceType>;
  using value_type = double[];
  using size_type = int;
  static constexpr int kRows =
      Kokkos::SpaceAccessibility<ExecutionSpace, Kokkos::HostSpace>::accessible ? 64 : 1;
  const unsigned value_count = 3;

  ConstView internal, damping, mass, inverseMass;
  Kokkos::View<const int*, DeviceType> loadSlot;                  ///< RowLoads::slot
  Kokkos::View<const double*, DeviceType> external, nextExternal; ///< at the loaded rows
  View velocity;                                                  ///< v_{n+1/2} in, v_{n+3/2} out
  View mean; ///< the mean velocity out, with WithMean
  double dt;
  bool damped, loaded;

  /// The number of work items for `rows` rows.
  static int blocks(int rows) { return (rows + kRows - 1) / kRows; }

  KOKKOS_INLINE_FUNCTION void operator()(const int block, double sums[]) const {
    double kinetic = sums[kKinetic], externalWork = sums[kExternalWork],
           dampingWork = sums[kDampingWork];
    const int first = block * kRows, numRows = static_cast<int>(velocity.extent(0));
    const int end = numRows - first < kRows ? numRows : first + kRows;
    for (int row = first; row < end; ++row) {
      double load = 0.0, nextLoad = 0.0;
      const int slot = loaded ? loadSlot(row) : -1;
      if (slot >= 0) {
        load = external(slot);
        nextLoad = nextExternal(slot);
      }
      const double p = velocity(row, 0);
      const double c = damped ? damping(row, 0) : 0.0;
      const double a = inverseMass(row, 0) * ((nextLoad - internal(row, 0)) - c);
      const double v = p + dt * a;
      velocity(row, 0) = v;
      if constexpr (WithMean)
        mean(row, 0) = 0.5 * p + 0.5 * v;
      const double increment = dt * p;
      kinetic += mass(row, 0) * p * v;
      if (slot >= 0) // elsewhere the term is 0 and adding it changes no sum
        externalWork += (0.5 * load + 0.5 * nextLoad) * increment;
      dampingWork += c * increment;
    }
    sums[kKinetic] = kinetic;
    sums[kExternalWork] = externalWork;
    sums[kDampingWork] = dampingWork;
  }
  KOKKOS_INLINE_FUNCTION void init(double sums[]) const {
    for (unsigned i = 0; i < value_count; ++i)
      sums[i] = 0.0;
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double sums[], const volatile double more[]) const {
    for (unsigned i = 0; i < value_count; ++i)
      sums[i] += more[i];
  }
};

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
    // Every vector of the loop is allocated here, once, and no more than the step needs: the
    // half-step velocity is updated in place (v_{n+1/2} between steps) in s.a (the leapfrog
    // never needs the acceleration once it has v_{1/2}), the damping force exists only with
    // damping, external forces and reactions only at the rows that have them, and a copy of
    // v_{n+1/2} is made only in steps that break links (they update the velocity twice).
    const bool damped = s.damped();
    Vector internal(map);
    Vector& halfVelocity = s.a;
    std::unique_ptr<Vector> damping = damped ? std::make_unique<Vector>(map) : nullptr;
    std::unique_ptr<Vector> halfBeforeBreaks;
    RowLoads loads(s, static_cast<int>(map->getNodeNumElements()));
    const std::size_t numConstrained = s.constrainedRows.size();
    std::vector<double> prescribedNext, prescribedAhead, reaction(numConstrained),
        constrainedHalf(numConstrained);
    std::vector<int> constrainedLoadSlot(numConstrained);
    for (std::size_t i = 0; i < numConstrained; ++i)
      constrainedLoadSlot[i] = s.loadedSlot(s.constrainedRows[i]);

    s.energy.stored = c.system.internalForce(s.d, internal);
    c.system.commitContact();
    loads.setNow(s, 0.0);
    // a_0 = M^-1 (F_ext - F_int - C v) at the free dofs.
    s.a.update(-1.0, internal, 0.0);
    {
      const auto av = s.a.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t i = 0; i < loads.rows.size(); ++i)
        av(loads.rows[i], 0) = loads.now[i] - fi(loads.rows[i], 0);
    }
    if (damped) {
      s.dampingForce(s.v, *damping);
      s.a.update(-1.0, *damping, 1.0);
    }
    s.a.elementWiseMultiply(1.0, s.inverseMass, s.a, 0.0);
    { // v_{1/2} = v_0 + dt/2 a_0, over a_0
      const auto half = halfVelocity.getLocalViewDevice(Tpetra::Access::ReadWrite);
      const auto v0 = s.v.getLocalViewDevice(Tpetra::Access::ReadOnly);
      const double halfStep = 0.5 * dt;
      Kokkos::parallel_for(
          "leapfrog start", Kokkos::RangePolicy<ExecutionSpace>(0, half.extent(0)),
          KOKKOS_LAMBDA(const int row) { half(row, 0) = v0(row, 0) + halfStep * half(row, 0); });
    }
    // A restart takes the state after its step instead (the histories up to it are copied).
    int first = 0;
    if (c.restart) {
      const Checkpoint& k = *c.restart;
      first = s.restoreShared(k, dt, steps);
      c.system.scatterOwned(requiredState(k, k.halfVelocity, "half_velocity"), halfVelocity);
      loads.now =
          c.system.scatterOwnedRows(requiredState(k, k.external, "external_force"), loads.rows);
      loads.copyNowToDevice();
      reaction =
          c.system.scatterOwnedRows(requiredState(k, k.reaction, "reaction"), s.constrainedRows);
    } else {
      s.initialEnergy = s.currentEnergy().held();
      s.write(0, steps, 0.0, internal);
    }
    // The leapfrog's own state beside the shared one.
    auto addState = [&](Checkpoint& k) {
      k.halfVelocity = c.system.gatherGlobal(halfVelocity);
      k.external = c.system.gatherGlobalRows(loads.rows, loads.now);
      k.reaction = c.system.gatherGlobalRows(s.constrainedRows, reaction);
    };

    // v_{n+3/2} from v_{n+1/2} (in halfVelocity, in place) and the forces at t_{n+1}, all rows
    // at once, and the mean velocity into s.v when `withMean`; returns this rank's sums of the
    // step's energy terms (LeapfrogSums' indices; the support work is the caller's).
    using Sums = std::array<double, 4>;
    auto runPass = [&](auto& update) {
      update.loadSlot = loads.slot;
      update.external = loads.nowDevice;
      update.nextExternal = loads.nextDevice;
      update.loaded = !loads.rows.empty();
      update.internal = internal.getLocalViewDevice(Tpetra::Access::ReadOnly);
      if (damped)
        update.damping = damping->getLocalViewDevice(Tpetra::Access::ReadOnly);
      update.mass = s.mass.getLocalViewDevice(Tpetra::Access::ReadOnly);
      update.inverseMass = s.inverseMass.getLocalViewDevice(Tpetra::Access::ReadOnly);
      update.velocity = halfVelocity.getLocalViewDevice(Tpetra::Access::ReadWrite);
      update.dt = dt;
      update.damped = damped;
      Sums local{};
      Kokkos::parallel_reduce("leapfrog update",
                              Kokkos::RangePolicy<ExecutionSpace>(
                                  0, update.blocks(static_cast<int>(update.velocity.extent(0)))),
                              update, local.data());
      return local;
    };
    auto updateVelocity = [&](bool withMean) {
      if (!withMean) {
        LeapfrogUpdate<false> pass;
        return runPass(pass);
      }
      LeapfrogUpdate<true> pass;
      pass.mean = s.v.getLocalViewDevice(Tpetra::Access::OverwriteAll);
      return runPass(pass);
    };
    // One reduction a step carries all the terms (collective).
    auto overRanks = [&](const Sums& local) {
      Sums global{};
      MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE,
                    MPI_SUM, c.system.mpiComm());
      return global;
    };

    c.progress.start(steps, steps * dt);
    for (int n = first; n < steps; ++n) {
      const double next = (n + 1) * dt;
      // Displacement update; prescribed dofs take their values, their velocity the quotient
      // (kept for the supports' work, the update overwrites it).
      s.prescribedRowValues(next, prescribedNext);
      {
        const auto dv = s.d.getLocalViewHost(Tpetra::Access::ReadWrite);
        const auto hv = halfVelocity.getLocalViewHost(Tpetra::Access::ReadWrite);
        for (std::size_t i = 0; i < s.constrainedRows.size(); ++i) {
          const int row = s.constrainedRows[i];
          hv(row, 0) = (prescribedNext[i] - dv(row, 0)) / dt;
          constrainedHalf[i] = hv(row, 0);
        }
      }
      s.d.update(dt, halfVelocity, 1.0);

      // Forces at t_{n+1} (and the fracture criterion in the same pass), then the next half-step
      // velocity.
      int failing = 0;
      s.energy.stored = c.fracture.enabled()
                            ? c.system.internalForceCheckingFracture(s.d, internal, failing)
                            : c.system.internalForce(s.d, internal);
      loads.setNext(s, next);
      if (damped)
        s.dampingForce(halfVelocity, *damping);
      const bool fieldStep = s.isFieldStep(n + 1, steps);
      if (failing > 0) {
        if (!halfBeforeBreaks)
          halfBeforeBreaks = std::make_unique<Vector>(map);
        halfBeforeBreaks->update(1.0, halfVelocity, 0.0);
      }
      auto sums = updateVelocity(fieldStep);
      // Links that violate the criterion break at the end of the step (all of them). What they
      // take with them is the drop of the leapfrog's energy 1/2 v_{n+1/2}' M v_{n+3/2} + W + W_c
      // that removing them causes, which books the break exactly in the scheme's own energy:
      // cells a compressed link pressed into each other now store contact energy W_c instead.
      if (failing > 0 && c.fracture.breakFound(next, 0, false) > 0) {
        const double before = 0.5 * overRanks(sums)[LeapfrogSums::kKinetic] + s.energy.stored +
                              c.system.contactPotential();
        s.energy.stored = c.system.internalForce(s.d, internal);
        halfVelocity.update(1.0, *halfBeforeBreaks, 0.0);
        sums = updateVelocity(fieldStep);
        c.fracture.addEnergy(before - (0.5 * overRanks(sums)[LeapfrogSums::kKinetic] +
                                       s.energy.stored + c.system.contactPotential()));
      }
      c.system.commitContact();

      // Work of the supports on prescribed dofs: the reaction M a + F_int - F_ext there, with
      // the acceleration of the prescribed motion, (p(t_{n+2}) - 2 p(t_{n+1}) + p(t_n)) / dt^2.
      double& supportWork = sums[LeapfrogSums::kSupportWork];
      if (!s.constrainedRows.empty()) {
        s.prescribedRowValues(next + dt, prescribedAhead);
        const auto m = s.mass.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto dv = s.d.getLocalViewHost(Tpetra::Access::ReadOnly);
        const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
        for (std::size_t i = 0; i < numConstrained; ++i) {
          const int row = s.constrainedRows[i];
          const double velocityAhead = (prescribedAhead[i] - dv(row, 0)) / dt;
          const double half = constrainedHalf[i]; // v_{n+1/2} there
          const int slot = constrainedLoadSlot[i];
          const double load = slot >= 0 ? loads.next[slot] : 0.0;
          const double nextReaction = m(row, 0) * (velocityAhead - half) / dt + fi(row, 0) - load;
          supportWork += (0.5 * reaction[i] + 0.5 * nextReaction) * (dt * half);
          reaction[i] = nextReaction;
        }
      }
      loads.advance();

      // Energy terms over [t_n, t_{n+1}]: trapezoidal power of loads and supports, damping at
      // mid-step, and the leapfrog's own kinetic energy, 1/2 v_{n-1/2}' M v_{n+1/2}: with it the
      // energy of a linear lattice is conserved exactly (the mean velocity's is off by
      // (omega dt / 2)^2). Every step has it: an instability shows first as energy from nowhere.
      const Sums totals = overRanks(sums);
      s.energy.externalWork += totals[LeapfrogSums::kExternalWork];
      s.energy.damping += totals[LeapfrogSums::kDampingWork];
      s.energy.externalWork += totals[LeapfrogSums::kSupportWork];
      s.energy.kinetic = 0.5 * totals[LeapfrogSums::kKinetic];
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
