#include "fracsim/solvers/static_problem.hpp"

namespace fracsim {

StaticProblem::StaticProblem(const LinkSystem& system)
    : system_(system), externalForce_(Teuchos::rcp(new Vector(system.ownedMap()))) {}

void StaticProblem::evaluate(const Vector& x, Vector& residual, CrsMatrix* jacobian) {
  storedEnergy_ = jacobian ? system_.internalForceAndTangent(x, residual, *jacobian)
                           : system_.internalForce(x, residual);
  residual.update(-loadFactor_, *externalForce_, 1.0);
}

} // namespace fracsim
