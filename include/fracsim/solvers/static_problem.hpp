#pragma once
// Quasi-static equilibrium of the lattice under dead loads: r(x) = F_int(x) - F_ext.

#include "fracsim/parallel/link_system.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"

namespace fracsim {

/// The residual of static equilibrium, F_int(x) - lambda F_ext; its Jacobian is the consistent
/// tangent stiffness. lambda is 1 unless a quasi-static control sets it.
class StaticProblem : public ScaledProblem {
public:
  explicit StaticProblem(const LinkSystem& system);

  /// The external force of the current load step, on the owned dofs (set it before solving).
  Vector& externalForce() { return *externalForce_; }

  void evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) override;

  void setLoadFactor(double lambda) override { loadFactor_ = lambda; }

  /// The stored energy at the last evaluation [J].
  double storedEnergy() const { return storedEnergy_; }

private:
  const LinkSystem& system_;
  Teuchos::RCP<Vector> externalForce_;
  double storedEnergy_ = 0.0;
  double loadFactor_ = 1.0;
};

} // namespace fracsim
