#include "fracsim/base/errors.hpp"

#include <sstream>

namespace fracsim {

std::string teuchosMessage(const std::string& what) {
  std::istringstream lines(what);
  std::string line, message;
  while (std::getline(lines, line)) {
    const bool location = line.find(".C:") != std::string::npos ||
                          line.find(".cpp:") != std::string::npos ||
                          line.find(".hpp:") != std::string::npos;
    if (line.empty() || location || line.rfind("Throw number", 0) == 0 ||
        line.rfind("Throw test that evaluated to true", 0) == 0)
      continue;
    message += (message.empty() ? "" : " ") + line;
  }
  return message.empty() ? what : message;
}

} // namespace fracsim
