#pragma once
// SIGINT and SIGTERM stop a run cleanly instead of killing it: the time loops finish the step,
// write the state they reached, and the run ends with its outputs kept (DIR.failed) and a
// message, exit status 128 + the signal as shells expect.

#include <mpi.h>

#include <stdexcept>
#include <string>

namespace fracsim {

/// Thrown by a time loop that stopped because a signal asked it to.
class Interrupted : public std::runtime_error {
public:
  Interrupted(const std::string& what, int signal) : std::runtime_error(what), signal_(signal) {}
  /// The signal that asked for the stop.
  int signal() const { return signal_; }

private:
  int signal_;
};

/// What a run stopped by `signal` after `where` ("step 3 of 100") at time t says, its outputs
/// kept in `directory`.failed.
std::string stopMessage(const std::string& scheme, int signal, const std::string& where, double t,
                        const std::string& directory);

/// Makes SIGINT and SIGTERM ask for a stop instead of killing the process (the program does;
/// the tests do not).
void installStopHandlers();

/// Asks for a stop as the signal `signal` would (for tests).
void requestStop(int signal);

/// The signal that asked this process to stop, or 0 (not collective: for waits outside the
/// time loop, such as reading the deck).
int requestedStopSignal();

/// Clears a stop request (for tests).
void clearStopRequest();

/// The signal that asked to stop on any rank of `comm`, or 0. Collective every `every` steps
/// (MPI_Allreduce), so every rank must call it at every step; in between it returns 0.
int stopSignal(MPI_Comm comm, long step, long every = 20);

} // namespace fracsim
