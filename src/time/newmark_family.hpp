#pragma once
// The implicit schemes of the Newmark family (Newmark, HHT-alpha): one stepping loop, solved by
// Newton on d_{n+1} with the scheme's residual and consistent Jacobian. Private to src/time.

#include "fracsim/time/dynamic_state.hpp"

namespace fracsim {

/// alpha, beta, gamma of M a_{n+1} + (1 + alpha)(F_{n+1} + C v_{n+1}) - alpha (F_n + C v_n)
/// = (1 + alpha) P_{n+1} - alpha P_n, with Newmark's updates (alpha = 0: Newmark).
struct NewmarkCoefficients {
  double alpha = 0.0;
  double beta = 0.25;
  double gamma = 0.5;
};

/// Runs the whole Newmark-family time stepping of a deck.
void runNewmarkFamily(IntegratorContext& context, const NewmarkCoefficients& coefficients,
                      const std::string& scheme);

} // namespace fracsim
