#include "fracsim/io/output_directory.hpp"

#include "fracsim/base/errors.hpp"

#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

namespace fracsim {

namespace {

int rankOf(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

/// Broadcasts rank 0's error message (empty: success) and throws it on every rank.
void shareOutcome(MPI_Comm comm, std::string message) {
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm);
  if (length > 0)
    throw InputError(message);
}

std::string withoutTrailingSlash(std::string path) {
  while (path.size() > 1 && path.back() == '/')
    path.pop_back();
  return path;
}

} // namespace

OutputDirectory::OutputDirectory(const std::string& directory, const std::string& parameterPath,
                                 MPI_Comm comm)
    : directory_(withoutTrailingSlash(directory)), staging_(directory_ + ".running"), comm_(comm) {
  std::string problem;
  if (rankOf(comm) == 0) {
    std::error_code error;
    if (fs::exists(directory_, error) && !fs::is_directory(directory_, error))
      problem = parameterPath + ": '" + directory_ + "' exists and is not a directory";
    if (problem.empty()) {
      fs::remove_all(staging_, error);
      if (!fs::create_directories(staging_, error) || error)
        problem = parameterPath + ": cannot create '" + staging_ + "': " + error.message();
    }
  }
  shareOutcome(comm, problem);
}

OutputDirectory::~OutputDirectory() {
  if (open_) {
    try {
      abandon();
    } catch (...) {
      // Destructors must not throw; the staging folder stays where it is.
    }
  }
}

std::string OutputDirectory::file(const std::string& name) const {
  return staging_ + "/" + name;
}

void OutputDirectory::commit() {
  MPI_Barrier(comm_);
  std::string problem;
  if (rankOf(comm_) == 0) {
    std::error_code error;
    const std::string previous = directory_ + ".previous";
    fs::remove_all(previous, error);
    if (fs::exists(directory_))
      fs::rename(directory_, previous, error);
    if (!error)
      fs::rename(staging_, directory_, error);
    if (error)
      problem = "cannot move the results from '" + staging_ + "' to '" + directory_ +
                "': " + error.message();
    else
      fs::remove_all(previous, error);
  }
  open_ = false;
  shareOutcome(comm_, problem);
}

void OutputDirectory::abandon() {
  open_ = false;
  if (rankOf(comm_) != 0)
    return;
  std::error_code error;
  const std::string failed = directory_ + ".failed";
  fs::remove_all(failed, error);
  fs::rename(staging_, failed, error);
}

} // namespace fracsim
