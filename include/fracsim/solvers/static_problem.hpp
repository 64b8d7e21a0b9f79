#pragma once
// Quasi-static equilibrium of the lattice under dead loads: r(x) = F_int(x) - F_ext.

#include "fracsim/parallel/link_system.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"

namespace fracsim {

/// The residual of static equilibrium; its Jacobian is the consistent tangent stiffness.
class StaticProblem : public NonlinearProblem {
public:
  explicit StaticProblem(const LinkSystem& system);

  /// The external force of the current load step, on the owned dofs (set it before solving).
  Vector& externalForce() { return *externalForce_; }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override;

  /// The stored energy at the last evaluation [J].
  double storedEnergy() const { return storedEnergy_; }

private:
  const LinkSystem& system_;
  Teuchos::RCP<Vector> externalForce_;
  double storedEnergy_ = 0.0;
};

} // namespace fracsim
