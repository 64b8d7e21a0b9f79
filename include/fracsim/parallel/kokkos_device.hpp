#pragma once
// Where the kernels run, named without Trilinos: kernel headers include this instead of the
// Tpetra types, which check (parallel/tpetra_types.hpp) that it is the device of Tpetra's
// default node.

#include <Kokkos_Core.hpp>

namespace fracsim {

/// The execution space the kernels run in: Kokkos's default one, which Tpetra's default node
/// uses too.
using ExecutionSpace = Kokkos::DefaultExecutionSpace;
/// The device of the kernels' views (the execution space and its memory).
using DeviceType = Kokkos::Device<ExecutionSpace, ExecutionSpace::memory_space>;

} // namespace fracsim
