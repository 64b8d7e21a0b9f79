#pragma once

#include <stdexcept>
#include <string>

namespace fracsim {

/// A problem with the user's input (deck, geometry file, command line): the message names the
/// parameter path, or the file and line, at fault. The program reports it and exits non-zero.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

} // namespace fracsim
