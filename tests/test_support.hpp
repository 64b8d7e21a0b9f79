#pragma once
// Helpers shared by the tests that run decks through the program.

#include "fracsim/app/simulation.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/geometry/geometry_source.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fracsim::testing {

/// An empty scratch folder shared by all ranks of MPI_COMM_WORLD, named after the suite, the
/// number of ranks (so that the 1- and 2-rank runs of a test do not collide) and `name`.
inline std::filesystem::path scratch(const std::string& suite, const std::string& name) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fracsim_" + suite + "_np" + std::to_string(size)) / name;
  if (rank == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

/// A Voronoi lattice of the concrete density on the rectangle {x0, y0, x1, y1} with cells of
/// about `cellSize`, as a Geometry list with defaults would build it.
inline Lattice voronoiLattice(const std::vector<double>& domain, double cellSize) {
  Teuchos::ParameterList geometry;
  geometry.set("Type", "Voronoi");
  auto& voronoi = geometry.sublist("Voronoi");
  voronoi.set("Domain", Teuchos::Array<double>(domain));
  voronoi.set("Cell Size", cellSize);
  fillDefaults(geometry, geometryValidParameters());
  return buildLattice(geometry, "Geometry", 2400.0, ".");
}

/// The numbers of a CSV file's rows after its header.
inline std::vector<std::vector<double>> readCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
      row.push_back(std::strtod(field.c_str(), nullptr)); // stod throws on denormals
    rows.push_back(row);
  }
  return rows;
}

/// Writes `deck` into `dir` and runs it there on MPI_COMM_WORLD; returns the exit status, with
/// the error in `message` when the run threw.
inline int runDeckIn(const std::filesystem::path& dir, const std::string& deck,
                     std::string* message = nullptr) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::ofstream(dir / "deck.xml") << deck;
  MPI_Barrier(MPI_COMM_WORLD);
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  std::ostringstream log;
  int status = 0;
  try {
    status = fracsim::runDeck((dir / "deck.xml").string(), MPI_COMM_WORLD, log);
  } catch (const std::exception& e) {
    status = 1;
    if (message)
      *message = e.what();
  }
  std::filesystem::current_path(cwd);
  MPI_Barrier(MPI_COMM_WORLD);
  return status;
}

/// runDeckIn() for a deck that must run: a thrown error fails the current test with its message.
inline int runDeckChecked(const std::filesystem::path& dir, const std::string& deck) {
  std::string message;
  const int status = runDeckIn(dir, deck, &message);
  if (!message.empty())
    ADD_FAILURE() << message;
  return status;
}

} // namespace fracsim::testing
