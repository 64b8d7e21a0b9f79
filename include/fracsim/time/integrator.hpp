#pragma once
// The time-integrator strategy: one class per scheme, registered under its Time Integrator/Type
// name (Registrar<Integrator, Scheme>), configured by its own sublist.

#include <Teuchos_ParameterList.hpp>

#include <iosfwd>
#include <stdexcept>

namespace fracsim {

struct Checkpoint;

struct Model;
class FractureState;
class LinkSystem;
class Progress;
class RunOutput;

/// A run that could not be completed (a step whose nonlinear solve failed, ...): the message
/// says which step and why. The outputs written so far are kept in DIRECTORY.failed.
class SolutionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// What a scheme works on during a run.
struct IntegratorContext {
  const Model& model;
  LinkSystem& system;
  RunOutput& output;
  FractureState& fracture; ///< broken links; schemes break links through it
  std::ostream& log;       ///< what the run does, line by line (rank 0 writes)
  Progress& progress;      ///< steps taken, on standard error (schemes report every step)
  const Checkpoint* restart = nullptr; ///< the state to continue from (--restart), or null
};

/// A time-stepping scheme.
class Integrator {
public:
  virtual ~Integrator() = default;

  /// The scheme's sublist Time Integrator/<Type>: defaults, validators, documentation.
  virtual Teuchos::ParameterList validParameters() const = 0;

  /// Runs from t = 0 to Final Time, writing every output step; throws SolutionError when a
  /// step cannot be completed.
  virtual void run(IntegratorContext& context) = 0;
};

} // namespace fracsim
