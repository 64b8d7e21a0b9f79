#pragma once
// The time-stepping strategy (after Trilinos Tempus's split of integrator and stepper): one class
// per scheme, registered under its Time Integrator/Type name (Registrar<Stepper, Scheme>), which
// declares its sublist, reads it once at set-up, and advances the state by one step. The loop
// around the steps (start and restart, outputs, checkpoints, stop signals, step cutting, the
// energy-balance check, progress) is the TimeLoop's, written once for every scheme.

#include "fracsim/time/time_settings.hpp"

#include <Teuchos_ParameterList.hpp>

#include <iosfwd>
#include <string>

namespace fracsim {

struct Checkpoint;
struct MotionState;
struct RunContext;

/// What the time loop does around a scheme's steps.
struct StepperTraits {
  std::string name;                 ///< the scheme in messages ("Central Difference")
  std::string summary;              ///< what kind of scheme, for the deck reference ("explicit")
  bool cutsSteps = false;           ///< a step that does not converge is halved (implicit)
  bool checksEnergyBalance = false; ///< the run stops at energy from nowhere (explicit)
  bool restartable = true;          ///< writes checkpoints and restarts from them
  bool writesEveryStep = false;     ///< every step is an output step, whatever Output/Interval
  std::string stepName = "step";    ///< a step in messages ("load step")
  bool findsLoadFactor = false;     ///< loads and prescribed motions scale with a load factor the
                                    ///< scheme solves for (sensors.csv gets a load_factor column)
};

/// The steps a run takes: `steps` of `dt` up to Final Time.
struct StepPlan {
  int steps = 0;
  double dt = 0.0; ///< [s]
};

/// A time-stepping scheme.
class Stepper {
public:
  virtual ~Stepper() = default;

  /// The scheme's sublist Time Integrator/<Type>: defaults, validators, documentation.
  virtual Teuchos::ParameterList validParameters() const = 0;
  /// Reads the validated Time Integrator list (its own sublist and what it shares) into typed
  /// settings, once, at set-up.
  virtual void readSettings(const Teuchos::ParameterList& timeIntegrator) = 0;
  /// What the loop does around this scheme's steps.
  virtual StepperTraits traits() const = 0;
  /// The steps a run of `time` takes as far as the deck says, before the lattice is built
  /// (its critical step may shorten an explicit step): Final Time / Time Step, unless the
  /// scheme counts its steps otherwise. Set-up refuses more than kMaxSteps.
  virtual double plannedSteps(const TimeSettings& time) const {
    return time.finalTime / time.timeStep;
  }

  /// Sets the scheme up on `run` and `state` (at t = 0, before a restart takes its state) and
  /// returns its steps; both must outlive the stepper's use. InputError on settings that
  /// cannot work for this lattice (a step above the critical step).
  virtual StepPlan initialize(RunContext& run, MotionState& state) = 0;
  /// The scheme's own part of a checkpoint (the shared state is the loop's).
  virtual void save(Checkpoint& /*checkpoint*/) const {}
  /// Takes the scheme's own part of a checkpoint (after the loop took the shared state).
  virtual void restore(const Checkpoint& /*checkpoint*/) {}
  /// Readies the first step, step `first` + 1: at t = 0 (first = 0) the start of the scheme
  /// (initial accelerations, the leapfrog's half step); after a restart what the checkpoint
  /// does not hold. The state's internal force and energy are then those of d.
  virtual void start(int first) = 0;
  /// Takes step `step` (1-based) over [start, start + length] (a whole step, or a part of a
  /// cut one); returns false, leaving the state as it was, when its solve did not converge.
  /// `fieldStep`: the loop writes the fields of this step (what only they need is made then).
  virtual bool takeStep(int step, double start, double length, bool fieldStep) = 0;
  /// Whether the run has done what it was asked before its last step (a controlled static run
  /// whose load fell below its stop fraction): the loop ends after the step just taken.
  virtual bool reachedEnd() const { return false; }
  /// The time reached after `step` steps [s].
  virtual double stepTime(int step) const = 0;
  /// Writes what the run of `steps` steps, `cutSteps` of them cut, did as a whole (Newton
  /// iterations, ...) on `log`; called on rank 0 only.
  virtual void finish(std::ostream& /*log*/, int /*steps*/, int /*cutSteps*/) const {}
  /// The Newton iterations taken so far (the implicit schemes; 0 for the others).
  virtual long newtonIterations() const { return 0; }
  /// Counts `iterations` taken by the stepper this one takes over from (a repartition), so that
  /// finish() reports the whole run.
  virtual void addEarlierIterations(long /*iterations*/) {}
};

} // namespace fracsim
