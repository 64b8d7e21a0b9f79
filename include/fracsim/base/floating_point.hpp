#pragma once
// The floating-point mode of fracsim's programs.

#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace fracsim {

/// Makes this thread (and the threads it starts) flush subnormal results and operands to zero.
/// Ahead of an explicit wave's front the lattice's precursor decays through the subnormal
/// range (below 2.2e-308), where every x86 operation takes a microcode assist of a hundred
/// cycles or more: it cost 7-11 % of an explicit step on a half-kicked triangular lattice.
/// No result above 1e-307 changes. Called by the programs' main before anything starts
/// threads; the library itself leaves its caller's mode alone.
inline void flushSubnormalsToZero() {
#if defined(__SSE2__)
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
#endif
}

} // namespace fracsim
