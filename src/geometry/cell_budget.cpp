#include "fracsim/geometry/cell_budget.hpp"

#include "fracsim/base/errors.hpp"

#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fracsim {

namespace {

/// MemAvailable of /proc/meminfo [bytes], or 0 when it cannot be read.
double memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kilobytes = 0.0;
  std::string unit;
  while (in >> key >> kilobytes >> unit)
    if (key == "MemAvailable:")
      return kilobytes * 1024.0;
  return 0.0;
}

/// A number in a file of one line (the cgroup's memory.max, "max" when unlimited), or -1.
double numberInFile(const char* path) {
  std::ifstream in(path);
  double value = -1.0;
  if (!(in >> value))
    return -1.0;
  return value;
}

int ranksOnThisNode() {
  for (const char* name : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"})
    if (const char* value = std::getenv(name); value != nullptr && std::atoi(value) > 0)
      return std::atoi(value);
  int initialized = 0;
  MPI_Initialized(&initialized);
  int size = 1;
  if (initialized)
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

std::string gigabytes(double bytes) {
  std::ostringstream out;
  out.precision(3);
  out << bytes / 1.0e9 << " GB";
  return out.str();
}

} // namespace

double availableMemoryPerRank() {
  double available = memAvailable();
  if (available <= 0.0)
    available =
        static_cast<double>(sysconf(_SC_AVPHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  const double limit = numberInFile("/sys/fs/cgroup/memory.max");
  const double used = numberInFile("/sys/fs/cgroup/memory.current");
  if (limit > 0.0 && used >= 0.0)
    available = std::min(available, std::max(0.0, limit - used));
  return available / ranksOnThisNode();
}

void checkCellCount(double cells, const std::string& where) {
  std::ostringstream count;
  count.precision(3);
  count << cells;
  if (!(cells <= kMaxCells))
    throw InputError(where + ": gives about " + count.str() +
                     " cells, more than fracsim builds (2e8); use a larger one");
  const double needed = cells * kBytesPerCell;
  const double available = availableMemoryPerRank();
  if (needed > available)
    throw InputError(where + ": gives about " + count.str() + " cells, which need at least " +
                     gigabytes(needed) + " of memory per rank (" +
                     std::to_string(static_cast<int>(kBytesPerCell)) + " bytes a cell); " +
                     gigabytes(available) + " is available to each rank of this machine; " +
                     "use a larger one");
}

} // namespace fracsim
