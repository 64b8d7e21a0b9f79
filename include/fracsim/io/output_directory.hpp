#pragma once
// A run writes into "<Directory>.running" and renames it to <Directory> only when it succeeds,
// so that a failed run never changes an existing output directory.

#include <mpi.h>

#include <string>

namespace fracsim {

/// The staging folder of one run's outputs, shared by all ranks of `comm`.
class OutputDirectory {
public:
  /// Creates an empty staging folder beside `directory` (rank 0; a stale one from a killed run
  /// is replaced). InputError naming `parameterPath` when it cannot be created.
  OutputDirectory(const std::string& directory, const std::string& parameterPath, MPI_Comm comm);
  /// Abandons the run unless commit() was called.
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The path of `name` inside the staging folder.
  std::string file(const std::string& name) const;

  /// Replaces `directory` by the staging folder (collective).
  void commit();

  /// Keeps the staging folder as "<directory>.failed" for inspection; `directory` is untouched.
  void abandon();

  /// The final directory.
  const std::string& directory() const { return directory_; }

private:
  std::string directory_;
  std::string staging_;
  MPI_Comm comm_;
  bool open_ = true;
};

} // namespace fracsim
