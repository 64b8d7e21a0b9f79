#pragma once
// Checks of the command line made before anything parses it: Kokkos aborts the process on a
// malformed option of its own ("terminate called"), and Teuchos' parser takes an empty value
// ("--restart=") as an option not given.

#include <string>

namespace fracsim {

/// What is wrong with the command line, or "" when nothing is: an option of fracsim given an
/// empty value (--xml=, --restart=, --format=), or a Kokkos option that takes an integer
/// (--kokkos-threads, --kokkos-numa, --kokkos-device-id, --kokkos-num-devices and their short
/// forms) without a whole, positive one. The program exits with status 2 on it.
std::string commandLineProblem(int argc, const char* const argv[]);

} // namespace fracsim
