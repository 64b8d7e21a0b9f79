#pragma once
// The implicit schemes of the Newmark family (Newmark, HHT-alpha): one stepper, solved by Newton
// on d_{n+1} with the scheme's residual and consistent Jacobian; each scheme says how its
// coefficients follow from its sublist. Private to src/time.

#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/time/dynamics.hpp"
#include "fracsim/time/stepper.hpp"

#include <memory>
#include <optional>
#include <string>

namespace fracsim {

/// alpha, beta, gamma of M a_{n+1} + (1 + alpha)(F_{n+1} + C v_{n+1}) - alpha (F_n + C v_n)
/// = (1 + alpha) P_{n+1} - alpha P_n, with Newmark's updates (alpha = 0: Newmark).
struct NewmarkCoefficients {
  double alpha = 0.0;
  double beta = 0.25;
  double gamma = 0.5;
};

class NewmarkStep;

/// A scheme of the Newmark family; the derived class declares its sublist and reads its
/// coefficients.
class NewmarkFamily : public Stepper {
public:
  /// `name` is the scheme's Time Integrator/Type.
  explicit NewmarkFamily(std::string name);
  ~NewmarkFamily() override;

  StepperTraits traits() const override;
  StepPlan initialize(RunContext& run, MotionState& state) override;
  void save(Checkpoint& checkpoint) const override;
  void restore(const Checkpoint& checkpoint) override;
  void start(int first) override;
  bool takeStep(int step, double start, double length, bool fieldStep) override;
  double stepTime(int step) const override { return step * dt_; }
  void finish(std::ostream& log, int steps, int cutSteps) const override;
  long newtonIterations() const override { return totalIterations_; }
  void addEarlierIterations(long iterations) override { totalIterations_ += iterations; }

protected:
  NewmarkCoefficients coefficients_; ///< set by the derived class's readSettings()

private:
  std::string name_;
  RunContext* run_ = nullptr;
  MotionState* state_ = nullptr;
  std::unique_ptr<Dynamics> dynamics_;
  std::unique_ptr<NonlinearSolver> solver_;
  double dt_ = 0.0;
  /// The forces of t_n and the vectors of a step, made once.
  std::unique_ptr<Vector> damping_, load_, nextLoad_, prescribed_, x_, nextAcceleration_,
      nextVelocity_, nextInternal_, nextDamping_, increment_, mean_;
  std::unique_ptr<NewmarkStep> nominal_; ///< the residual of a whole step
  std::unique_ptr<NewmarkStep> cut_;     ///< the residual of a cut step, of its own length
  long totalIterations_ = 0;
};

} // namespace fracsim
