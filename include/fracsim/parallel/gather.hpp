#pragma once
// Collecting what every rank found, for decisions that all ranks must take alike.

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace fracsim {

/// The MPI datatype of T (the element types the gathers below carry).
template <class T> MPI_Datatype mpiType();
template <> inline MPI_Datatype mpiType<double>() {
  return MPI_DOUBLE;
}
template <> inline MPI_Datatype mpiType<std::uint64_t>() {
  return MPI_UINT64_T;
}

/// Every rank's `local` values, concatenated in rank order, on every rank (collective).
template <class T>
std::vector<T> allGatherConcatenated(const std::vector<T>& local, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int count = static_cast<int>(local.size());
  std::vector<int> counts(static_cast<std::size_t>(size)),
      offsets(static_cast<std::size_t>(size), 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r)
    offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(local.data(), count, mpiType<T>(), all.data(), counts.data(), offsets.data(),
                 mpiType<T>(), comm);
  return all;
}

} // namespace fracsim
