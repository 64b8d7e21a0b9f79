#pragma once
// The errors that end a run with a message: the user's input at fault, or a run that could not
// be completed. Every layer may throw them; the program turns them into exit statuses.

#include <stdexcept>
#include <string>

namespace fracsim {

/// A problem with the user's input (deck, geometry file, command line): the message names the
/// parameter path, or the file and line, at fault. The program reports it and exits non-zero.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A run that could not be completed (a step whose nonlinear solve failed, ...): the message
/// says which step and why. The outputs written so far are kept in DIRECTORY.failed.
class SolutionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// The message of a Teuchos exception (TEUCHOS_TEST_FOR_EXCEPTION) without its source location
/// and throw counts ("./packages/nox/src/NOX_Direction_Factory.C:125:", "Throw number = 1",
/// "Throw test that evaluated to true: ..."), for messages to users; any other text unchanged.
std::string teuchosMessage(const std::string& what);

} // namespace fracsim
