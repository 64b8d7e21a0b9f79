#include "fracsim/app/command_line.hpp"

#include <array>
#include <cerrno>
#include <climits>
#include <cstdlib>

namespace fracsim {

namespace {

/// Whether `text` is a whole decimal integer of at least `least`.
bool isIntegerAtLeast(const std::string& text, long least) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  errno = 0;
  const long value = std::strtol(text.c_str(), nullptr, 10);
  return errno == 0 && value >= least && value <= INT_MAX;
}

struct IntegerOption {
  const char* name;
  long least;
};

// Kokkos 3.4's options that take an integer, each also without the "kokkos-" prefix.
constexpr std::array<IntegerOption, 6> kKokkosOptions{{{"threads", 1},
                                                       {"num-threads", 1},
                                                       {"numa", 1},
                                                       {"device-id", 0},
                                                       {"num-devices", 1},
                                                       {"ndevices", 1}}};

// fracsim's own options that take a value.
constexpr std::array<const char*, 3> kValueOptions{{"--xml", "--restart", "--format"}};

} // namespace

std::string commandLineProblem(int argc, const char* const argv[]) {
  for (int k = 1; k < argc; ++k) {
    const std::string argument = argv[k];
    const auto equals = argument.find('=');
    const std::string option = argument.substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : argument.substr(equals + 1);
    for (const char* name : kValueOptions)
      if (option == name && value.empty())
        return option + " needs a value (" + option + "=...), got none";
    for (const auto& kokkos : kKokkosOptions) {
      const std::string name = kokkos.name;
      if (option != "--kokkos-" + name && option != "--" + name)
        continue;
      // --kokkos-num-devices=N,SKIP: the device Kokkos skips follows a comma.
      const std::string count = name == "num-devices" ? value.substr(0, value.find(',')) : value;
      if (!isIntegerAtLeast(count, kokkos.least))
        return option + " needs a whole number of at least " + std::to_string(kokkos.least) + " (" +
               option + "=N), got \"" + value + "\"";
    }
  }
  return "";
}

} // namespace fracsim
