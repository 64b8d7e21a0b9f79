// Time Integrator/Type = Central Difference: the explicit leapfrog (docs/model.md, "Central
// Difference (explicit)") with the
// lumped mass (m, m, J):
//   v_{n+1/2} = v_{n-1/2} + dt M^-1 (F_ext(t_n) - F_int(d_n) - C v_{n-1/2}),
//   d_{n+1} = d_n + dt v_{n+1/2},
// started by a half step v_{1/2} = v_0 + dt/2 M^-1 (F_ext(0) - F_int(d_0) - C v_0). Prescribed
// dofs follow their values; their velocity is the difference quotient. Outputs carry
// v_n = (v_{n-1/2} + v_{n+1/2}) / 2, and the kinetic energy 1/2 v_{n-1/2}' M v_{n+1/2}.

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/io/checkpoint.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/parallel/ordered_sums.hpp"
#include "fracsim/time/dynamics.hpp"
#include "fracsim/time/fracture_state.hpp"
#include "fracsim/time/stepper.hpp"
#include "fracsim/time/time_settings.hpp"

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

  RowLoads(const Dynamics& dynamics, int numRows)
      : rows(dynamics.loadedRows()), slot("load slot", rows.empty() ? 0 : numRows),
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
  void setNow(const Dynamics& dynamics, double t) {
    dynamics.loadedRowForces(t, now);
    copyToDevice(now, nowDevice);
  }
  /// Copies `now` (set by a restart) to the device.
  void copyNowToDevice() { copyToDevice(now, nowDevice); }
  /// F_ext(t_{n+1}) at time t.
  void setNext(const Dynamics& dynamics, double t) {
    dynamics.loadedRowForces(t, next);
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
/// One work item is a block of kRows rows whose sums run in registers (added to memory row by
/// row, every store of a velocity could alias them, and the chain of loads and stores through
/// memory was most of the pass), from zero; the blocks' sums are added in block order
/// (parallel/ordered_sums.hpp), so they are the same bits on any number of threads.
template <bool WithMean> struct LeapfrogUpdate : LeapfrogSums {
  using View = Kokkos::View<double**, Kokkos::LayoutLeft, DeviceType>;
  using ConstView = Kokkos::View<const double**, Kokkos::LayoutLeft, DeviceType>;
  static constexpr int kRows = 64;

  ConstView internal, damping, mass, inverseMass;
  Kokkos::View<const int*, DeviceType> loadSlot;                  ///< RowLoads::slot
  Kokkos::View<const double*, DeviceType> external, nextExternal; ///< at the loaded rows
  View velocity;                                                  ///< v_{n+1/2} in, v_{n+3/2} out
  View mean; ///< the mean velocity out, with WithMean
  double dt;
  bool damped, loaded;

  /// The number of work items for `rows` rows.
  static int blocks(int rows) { return (rows + kRows - 1) / kRows; }

  /// Updates the rows of `block` and sets its sums.
  KOKKOS_INLINE_FUNCTION void operator()(const int block, double sums[3]) const {
    double kinetic = 0.0, externalWork = 0.0, dampingWork = 0.0;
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
};

/// The explicit central-difference scheme.
class CentralDifference : public Stepper {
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

  void readSettings(const Teuchos::ParameterList& timeIntegrator) override {
    timeStepFraction_ =
        timeIntegrator.sublist("Central Difference").get<double>("Time Step Fraction");
  }

  StepperTraits traits() const override {
    StepperTraits traits;
    traits.name = "Central Difference";
    traits.summary = "explicit";
    traits.checksEnergyBalance = true;
    return traits;
  }

  StepPlan initialize(RunContext& run, MotionState& state) override {
    run_ = &run;
    state_ = &state;
    dynamics_ = std::make_unique<Dynamics>(run, state);
    const double critical = dynamics_->criticalTimeStep();
    double dt = timeStepFraction_ > 0.0 ? timeStepFraction_ * critical : run.time.timeStep;
    if (dt > critical) {
      std::ostringstream message;
      message.precision(6);
      message << "fracsim/Time Integrator/Time Step: " << dt
              << " s exceeds the critical step of central differences, " << critical
              << " s (2 / omega_max for the lumped mass and the initial stiffness); use at most "
              << critical << " s or set Central Difference/Time Step Fraction";
      throw InputError(message.str());
    }
    const int steps = Dynamics::stepsFor(run.time.finalTime, dt);
    dt_ = run.time.finalTime / steps;
    if (run.system.comm()->getRank() == 0 && !run.repartitioned)
      run.log << "fracsim: central difference, " << steps << " steps of " << dt_
              << " s (critical step " << critical << " s)\n";

    // Every vector of the loop is allocated here, once, and no more than the step needs: the
    // half-step velocity is updated in place (v_{n+1/2} between steps) in the state's
    // acceleration (the leapfrog never needs it once it has v_{1/2}), the damping force exists
    // only with damping, external forces and reactions only at the rows that have them, and a
    // copy of v_{n+1/2} is made only in steps that break links (they update the velocity twice).
    const auto& map = run.system.ownedMap();
    if (dynamics_->damped())
      damping_ = std::make_unique<Vector>(map);
    loads_ = std::make_unique<RowLoads>(*dynamics_, static_cast<int>(map->getNodeNumElements()));
    const auto& constrainedRows = dynamics_->constrainedRows();
    reaction_.assign(constrainedRows.size(), 0.0);
    constrainedHalf_.assign(constrainedRows.size(), 0.0);
    constrainedLoadSlot_.resize(constrainedRows.size());
    for (std::size_t i = 0; i < constrainedRows.size(); ++i)
      constrainedLoadSlot_[i] = dynamics_->loadedSlot(constrainedRows[i]);
    return {steps, dt_};
  }

  void save(Checkpoint& checkpoint) const override {
    const LinkSystem& system = run_->system;
    checkpoint.halfVelocity = system.gatherGlobal(halfVelocity());
    checkpoint.external = system.gatherGlobalRows(loads_->rows, loads_->now);
    checkpoint.reaction = system.gatherGlobalRows(dynamics_->constrainedRows(), reaction_);
  }

  void restore(const Checkpoint& checkpoint) override {
    const LinkSystem& system = run_->system;
    system.scatterOwned(requiredState(checkpoint, checkpoint.halfVelocity, "half_velocity"),
                        halfVelocity());
    loads_->now = system.scatterOwnedRows(
        requiredState(checkpoint, checkpoint.external, "external_force"), loads_->rows);
    loads_->copyNowToDevice();
    reaction_ = system.scatterOwnedRows(requiredState(checkpoint, checkpoint.reaction, "reaction"),
                                        dynamics_->constrainedRows());
  }

  /// At t = 0 the half step v_{1/2} = v_0 + dt/2 a_0; a restart has v_{n+1/2} already.
  void start(int first) override {
    if (first > 0)
      return;
    MotionState& state = *state_;
    Vector& internal = state.internalForce;
    state.energy.stored = run_->system.internalForce(state.displacement, internal);
    run_->system.commitContact();
    loads_->setNow(*dynamics_, 0.0);
    // a_0 = M^-1 (F_ext - F_int - C v) at the free dofs.
    Vector& acceleration = state.acceleration;
    acceleration.update(-1.0, internal, 0.0);
    {
      const auto av = acceleration.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t i = 0; i < loads_->rows.size(); ++i)
        av(loads_->rows[i], 0) = loads_->now[i] - fi(loads_->rows[i], 0);
    }
    if (damping_) {
      dynamics_->dampingForce(state.velocity, *damping_);
      acceleration.update(-1.0, *damping_, 1.0);
    }
    acceleration.elementWiseMultiply(1.0, dynamics_->inverseMass(), acceleration, 0.0);
    { // v_{1/2} = v_0 + dt/2 a_0, over a_0
      const auto half = halfVelocity().getLocalViewDevice(Tpetra::Access::ReadWrite);
      const auto v0 = state.velocity.getLocalViewDevice(Tpetra::Access::ReadOnly);
      const double halfStep = 0.5 * dt_;
      Kokkos::parallel_for(
          "leapfrog start", Kokkos::RangePolicy<ExecutionSpace>(0, half.extent(0)),
          KOKKOS_LAMBDA(const int row) { half(row, 0) = v0(row, 0) + halfStep * half(row, 0); });
    }
  }

  bool takeStep(int step, double /*start*/, double /*length*/, bool fieldStep) override {
    MotionState& state = *state_;
    LinkSystem& system = run_->system;
    const Dynamics& dynamics = *dynamics_;
    const auto& constrainedRows = dynamics.constrainedRows();
    Vector& internal = state.internalForce;
    Vector& half = halfVelocity();
    RowLoads& loads = *loads_;
    const double dt = dt_;
    const double next = step * dt;
    // Displacement update; prescribed dofs take their values, their velocity the quotient
    // (kept for the supports' work, the update overwrites it).
    dynamics.prescribedRowValues(next, prescribedNext_);
    {
      const auto dv = state.displacement.getLocalViewHost(Tpetra::Access::ReadWrite);
      const auto hv = half.getLocalViewHost(Tpetra::Access::ReadWrite);
      for (std::size_t i = 0; i < constrainedRows.size(); ++i) {
        const int row = constrainedRows[i];
        hv(row, 0) = (prescribedNext_[i] - dv(row, 0)) / dt;
        constrainedHalf_[i] = hv(row, 0);
      }
    }
    state.displacement.update(dt, half, 1.0);

    // Forces at t_{n+1} (and the fracture criterion in the same pass), then the next half-step
    // velocity.
    int failing = 0;
    state.energy.stored =
        run_->fracture.enabled()
            ? system.internalForceCheckingFracture(state.displacement, internal, failing)
            : system.internalForce(state.displacement, internal);
    loads.setNext(dynamics, next);
    if (damping_)
      dynamics.dampingForce(half, *damping_);
    const bool withMean = fieldStep; // the outputs' mean velocity, on their steps only
    if (failing > 0) {
      if (!halfBeforeBreaks_)
        halfBeforeBreaks_ = std::make_unique<Vector>(system.ownedMap());
      halfBeforeBreaks_->update(1.0, half, 0.0);
    }
    auto sums = updateVelocity(withMean);
    // Links that violate the criterion break at the end of the step (all of them). What they
    // take with them is the drop of the leapfrog's energy 1/2 v_{n+1/2}' M v_{n+3/2} + W + W_c
    // that removing them causes, which books the break exactly in the scheme's own energy:
    // cells a compressed link pressed into each other now store contact energy W_c instead.
    if (failing > 0 && run_->fracture.breakFound(next, 0, false) > 0) {
      const double before = 0.5 * overRanks(sums)[LeapfrogSums::kKinetic] + state.energy.stored +
                            system.contactPotential();
      state.energy.stored = system.internalForce(state.displacement, internal);
      half.update(1.0, *halfBeforeBreaks_, 0.0);
      sums = updateVelocity(withMean);
      run_->fracture.addEnergy(before - (0.5 * overRanks(sums)[LeapfrogSums::kKinetic] +
                                         state.energy.stored + system.contactPotential()));
    }
    system.commitContact();

    // Work of the supports on prescribed dofs: the reaction M a + F_int - F_ext there, with
    // the acceleration of the prescribed motion, (p(t_{n+2}) - 2 p(t_{n+1}) + p(t_n)) / dt^2.
    // The same reaction goes to the sensors (C v is 0 at prescribed dofs: Dynamics).
    double& supportWork = sums[LeapfrogSums::kSupportWork];
    if (!constrainedRows.empty()) {
      dynamics.prescribedRowValues(next + dt, prescribedAhead_);
      const auto m = dynamics.mass().getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto dv = state.displacement.getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto fi = internal.getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t i = 0; i < constrainedRows.size(); ++i) {
        const int row = constrainedRows[i];
        const double velocityAhead = (prescribedAhead_[i] - dv(row, 0)) / dt;
        const double halfThere = constrainedHalf_[i]; // v_{n+1/2} there
        const int slot = constrainedLoadSlot_[i];
        const double load = slot >= 0 ? loads.next[slot] : 0.0;
        const double nextReaction =
            m(row, 0) * (velocityAhead - halfThere) / dt + fi(row, 0) - load;
        supportWork += (0.5 * reaction_[i] + 0.5 * nextReaction) * (dt * halfThere);
        reaction_[i] = nextReaction;
        state.supportReaction[i] = nextReaction;
      }
    }
    loads.advance();

    // Energy terms over [t_n, t_{n+1}]: trapezoidal power of loads and supports, damping at
    // mid-step, and the leapfrog's own kinetic energy, 1/2 v_{n-1/2}' M v_{n+1/2}: with it the
    // energy of a linear lattice is conserved exactly (the mean velocity's is off by
    // (omega dt / 2)^2). Every step has it: an instability shows first as energy from nowhere.
    const Sums totals = overRanks(sums);
    state.energy.externalWork += totals[LeapfrogSums::kExternalWork];
    state.energy.damping += totals[LeapfrogSums::kDampingWork];
    state.energy.externalWork += totals[LeapfrogSums::kSupportWork];
    state.energy.kinetic = 0.5 * totals[LeapfrogSums::kKinetic];
    return true;
  }

  double stepTime(int step) const override { return step * dt_; }

private:
  using Sums = std::array<double, 4>;

  /// v_{n+1/2} between steps: the state's acceleration holds it.
  Vector& halfVelocity() const { return state_->acceleration; }

  /// v_{n+3/2} from v_{n+1/2} (in place) and the forces at t_{n+1}, all rows at once, and the
  /// mean velocity into the state's velocity when `withMean`; returns this rank's sums of the
  /// step's energy terms (LeapfrogSums' indices; the support work is the caller's).
  Sums updateVelocity(bool withMean) const {
    if (!withMean) {
      LeapfrogUpdate<false> pass;
      return runPass(pass);
    }
    LeapfrogUpdate<true> pass;
    pass.mean = state_->velocity.getLocalViewDevice(Tpetra::Access::OverwriteAll);
    return runPass(pass);
  }

  /// Runs one velocity update pass over every owned row.
  template <class Update> Sums runPass(Update& update) const {
    update.loadSlot = loads_->slot;
    update.external = loads_->nowDevice;
    update.nextExternal = loads_->nextDevice;
    update.loaded = !loads_->rows.empty();
    update.internal = state_->internalForce.getLocalViewDevice(Tpetra::Access::ReadOnly);
    if (damping_)
      update.damping = damping_->getLocalViewDevice(Tpetra::Access::ReadOnly);
    update.mass = dynamics_->mass().getLocalViewDevice(Tpetra::Access::ReadOnly);
    update.inverseMass = dynamics_->inverseMass().getLocalViewDevice(Tpetra::Access::ReadOnly);
    update.velocity = halfVelocity().getLocalViewDevice(Tpetra::Access::ReadWrite);
    update.dt = dt_;
    update.damped = damping_ != nullptr;
    const auto sums = orderedSums<3>(
        "leapfrog update", update.blocks(static_cast<int>(update.velocity.extent(0))), update);
    Sums local{};
    for (int i = 0; i < 3; ++i)
      local[i] = sums[i];
    return local;
  }

  /// One reduction a step carries all the terms (collective).
  Sums overRanks(const Sums& local) const {
    Sums global{};
    MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM,
                  run_->system.mpiComm());
    return global;
  }

  double timeStepFraction_ = 0.0; ///< Central Difference/Time Step Fraction
  RunContext* run_ = nullptr;
  MotionState* state_ = nullptr;
  std::unique_ptr<Dynamics> dynamics_;
  double dt_ = 0.0;
  std::unique_ptr<Vector> damping_;          ///< C v_{n+1/2}, with damping only
  std::unique_ptr<Vector> halfBeforeBreaks_; ///< v_{n+1/2} of a step that breaks links
  std::unique_ptr<RowLoads> loads_;
  std::vector<double> prescribedNext_, prescribedAhead_; ///< p(t_{n+1}), p(t_{n+2})
  std::vector<double> reaction_;         ///< support reactions at t_n, per constrained row
  std::vector<double> constrainedHalf_;  ///< v_{n+1/2} of the constrained rows
  std::vector<int> constrainedLoadSlot_; ///< the loaded slot of each constrained row, or -1
};

const Registrar<Stepper, CentralDifference> registrar("Central Difference");

} // namespace

} // namespace fracsim
