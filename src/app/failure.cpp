#include "fracsim/app/failure.hpp"

#include <chrono>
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

} // namespace fracsim
