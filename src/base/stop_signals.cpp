#include "fracsim/base/stop_signals.hpp"

#include <csignal>
#include <sstream>

namespace fracsim {

namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void onStopSignal(int signal) {
  requested = signal;
}

} // namespace

std::string stopMessage(const std::string& scheme, int signal, const std::string& where, double t,
                        const std::string& directory) {
  std::ostringstream message;
  message << scheme << ": stopped by " << (signal == SIGINT ? "SIGINT" : "SIGTERM") << " after "
          << where << " (t = " << t
          << " s); the state there is the last output, and the outputs are kept in " << directory
          << ".failed";
  return message.str();
}

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

void requestStop(int signal) {
  requested = signal;
}

int requestedStopSignal() {
  return requested;
}

void clearStopRequest() {
  requested = 0;
}

int stopSignal(MPI_Comm comm, long step, long every) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1)
    return requested;
  // The ranks must agree on the step they stop at: they compare notes every `every` steps.
  if (every > 1 && step % every != 0)
    return 0;
  int signal = requested;
  MPI_Allreduce(MPI_IN_PLACE, &signal, 1, MPI_INT, MPI_MAX, comm);
  return signal;
}

} // namespace fracsim
