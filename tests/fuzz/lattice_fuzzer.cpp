// libFuzzer target: any bytes as the two CSV files of File geometry, nodes then links, split at
// the first line "%%". Reading must either succeed or throw InputError naming the file and
// line; any other exception, a crash or a sanitizer report is a bug.

#include "fracsim/base/errors.hpp"
#include "fracsim/geometry/lattice_file.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace {

/// A file of this process's own in the temporary folder.
std::string scratchFile(const char* name) {
  return "/tmp/fracsim_lattice_fuzzer_" + std::to_string(getpid()) + "_" + name;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find("\n%%\n");
  const std::string nodes = text.substr(0, split);
  const std::string links = split == std::string::npos ? std::string() : text.substr(split + 4);
  static const std::string nodesPath = scratchFile("nodes.csv"),
                           linksPath = scratchFile("links.csv");
  std::ofstream(nodesPath, std::ios::binary | std::ios::trunc) << nodes;
  std::ofstream(linksPath, std::ios::binary | std::ios::trunc) << links;
  try {
    fracsim::readLatticeFiles(nodesPath, linksPath);
  } catch (const fracsim::InputError&) {
  }
  return 0;
}
