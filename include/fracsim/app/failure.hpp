#pragma once
// A run that fails on every rank (a bad deck, a diverged solve: the ranks agree on those) ends
// with one message and its exit status; a failure of one rank alone (an I/O error of its own)
// would leave the others waiting in their next collective call, so it takes them down.

#include <mpi.h>

namespace fracsim {

/// How long the ranks that fail alike wait for each other [s]: they throw at the same step of
/// the same collective work (a deck error at once, a diverged solve after the same reduction).
inline constexpr double kFailureAgreementSeconds = 10.0;

/// Whether every rank of `comm` calls this within `timeoutSeconds` of the calling rank (each
/// rank that fails calls it once). `comm` must serve this call alone: a duplicate of the run's
/// communicator, so that it cannot match a collective call of the ranks that did not fail.
bool everyRankFailed(MPI_Comm comm, double timeoutSeconds);

} // namespace fracsim
