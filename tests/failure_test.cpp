// everyRankFailed: the ranks that fail alike agree at once; a rank that fails alone learns it
// within the timeout (and the program then takes the others down: ctest cli_one_rank_fails).

#include "fracsim/app/failure.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

TEST(FailureAgreement, RanksFailingAlikeAgreeAtOnce) {
  MPI_Comm comm;
  MPI_Comm_dup(MPI_COMM_WORLD, &comm);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(fracsim::everyRankFailed(comm, 10.0));
  EXPECT_LT(secondsSince(start), 5.0);
  MPI_Comm_free(&comm);
}

TEST(FailureAgreement, ARankFailingAloneIsToldSoWithinTheTimeout) {
  MPI_Comm comm;
  MPI_Comm_dup(MPI_COMM_WORLD, &comm);
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (size == 1) {
    EXPECT_TRUE(fracsim::everyRankFailed(comm, 0.2)); // alone is everyone
  } else {
    // The last rank fails while the others work on (here: wait at a barrier of the run's own).
    if (rank == size - 1) {
      const auto start = std::chrono::steady_clock::now();
      EXPECT_FALSE(fracsim::everyRankFailed(comm, 0.2));
      EXPECT_GE(secondsSince(start), 0.2);
      EXPECT_LT(secondsSince(start), 5.0);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    // The others join later, which completes the agreement the last rank left pending.
    if (rank != size - 1) {
      EXPECT_TRUE(fracsim::everyRankFailed(comm, 10.0));
    }
  }
  MPI_Comm_free(&comm);
}
