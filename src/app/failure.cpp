#include "fracsim/app/failure.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/stop_signals.hpp"

#include <chrono>
#include <exception>
#include <ostream>
#include <thread>

namespace fracsim {

bool everyRankFailed(MPI_Comm comm, double timeoutSeconds) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1)
    return true;
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (true) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done)
      return true;
    if (std::chrono::steady_clock::now() > deadline)
      return false; // the request stays pending: the caller aborts the run
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

Failure currentFailure() {
  try {
    throw;
  } catch (const InputError& e) {
    return {1, "error", e.what()};
  } catch (const SolutionError& e) {
    return {4, "the run failed", e.what()};
  } catch (const Interrupted& e) {
    return {128 + e.signal(), "", e.what()};
  } catch (const std::exception& e) {
    return {3, "internal error", e.what()};
  } catch (...) {
    return {3, "internal error", "an unknown exception"};
  }
}

int FailureAgreement::settle() {
  const Failure failure = currentFailure();
  if (agreed_ || everyRankFailed(comm_, kFailureAgreementSeconds)) {
    agreed_ = true;
    return failure.status;
  }
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  err_ << "fracsim: " << (failure.kind.empty() ? "stopped" : failure.kind) << " on rank " << rank
       << " alone: " << failure.what << "\n"
       << std::flush;
  MPI_Abort(MPI_COMM_WORLD, failure.status);
  return failure.status;
}

} // namespace fracsim
