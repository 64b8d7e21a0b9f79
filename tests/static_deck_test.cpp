// The Static integrator through the whole program (inputs/cantilever.xml): the tip of the chain
// against the elastica, the force-displacement history, and the same run on 1 and 2 ranks.

#include "fracsim/app/simulation.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

int rank(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

/// Runs the deck on `comm` with the working directory `folder`; returns the exit status.
int runIn(const fs::path& folder, const std::string& deck, MPI_Comm comm) {
  if (rank(comm) == 0) {
    fs::remove_all(folder);
    fs::create_directories(folder);
  }
  MPI_Barrier(comm);
  const auto cwd = fs::current_path();
  fs::current_path(folder);
  std::ostringstream log;
  const int status = fracsim::runDeck(deck, comm, log);
  fs::current_path(cwd);
  return status;
}

/// The numbers of the last row of a CSV file.
std::vector<double> lastRow(const fs::path& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty())
      last = line;
  std::vector<double> values;
  std::stringstream fields(last);
  std::string field;
  while (std::getline(fields, field, ','))
    values.push_back(std::stod(field));
  return values;
}

const std::string kDeck = std::string(FRACSIM_SOURCE_DIR) + "/inputs/cantilever.xml";

} // namespace

TEST(StaticDeck, CantileverTipMatchesTheElastica) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const fs::path folder = fs::temp_directory_path() / ("fracsim_static_np" + std::to_string(size));
  ASSERT_EQ(runIn(folder, kDeck, MPI_COMM_WORLD), 0);
  MPI_Barrier(MPI_COMM_WORLD);
  const fs::path results = folder / "results" / "cantilever";
  const auto tip = lastRow(results / "tracked.csv"); // time,node,u,v,psi
  ASSERT_EQ(tip.size(), 5u);
  EXPECT_EQ(tip[0], 1.0);
  // The elastica at P L^2 / EI = 10 (shooting, as in elastica_test): -0.55500, 0.81061, 1.43029.
  EXPECT_NEAR(tip[2], -0.55500, 0.01 * 0.55500);
  EXPECT_NEAR(tip[3], 0.81061, 0.01 * 0.81061);
  EXPECT_NEAR(tip[4], 1.43029, 0.01 * 1.43029);
  const auto history = lastRow(results / "force_displacement.csv"); // time,u,v,psi,fx,fy,moment
  ASSERT_EQ(history.size(), 7u);
  EXPECT_EQ(history[2], tip[3]);
  // At equilibrium the link forces on the tip balance the load.
  EXPECT_NEAR(history[5], 166666.66666666667, 1e-8 * 166666.7);
  EXPECT_NEAR(history[4], 0.0, 1e-8 * 166666.7);
  const auto energy = lastRow(results / "energy.csv");
  EXPECT_NEAR(energy[2], energy[4], 0.02 * energy[4]); // stored vs external work (trapezoid)

  // The same deck alone on every rank gives the same tip as the distributed run (in a folder of
  // its own per rank count too: ctest runs the 1- and 2-rank tests at the same time).
  const fs::path alone =
      fs::temp_directory_path() / ("fracsim_static_alone_np" + std::to_string(size) + "_" +
                                   std::to_string(rank(MPI_COMM_WORLD)));
  ASSERT_EQ(runIn(alone, kDeck, MPI_COMM_SELF), 0);
  const auto reference = lastRow(alone / "results" / "cantilever" / "tracked.csv");
  for (int d = 2; d < 5; ++d)
    EXPECT_NEAR(tip[d], reference[d], 1e-10 * std::abs(reference[d]));
}

TEST(StaticDeck, VoronoiBlockUnderPrescribedDisplacementIsLinearAndRankIndependent) {
  const std::string deck = std::string(FRACSIM_TEST_DATA) + "/compression_static.xml";
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const fs::path folder =
      fs::temp_directory_path() / ("fracsim_compression_np" + std::to_string(size));
  ASSERT_EQ(runIn(folder, deck, MPI_COMM_WORLD), 0);
  MPI_Barrier(MPI_COMM_WORLD);
  std::ifstream in(folder / "results" / "compression" / "force_displacement.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ','))
      row.push_back(std::stod(field));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    // The prescribed top displacement is met exactly, and at strains of 1e-4 the response is
    // linear: the reaction grows in proportion (geometric effects are of order the strain).
    EXPECT_NEAR(rows[k][2], -1.0e-6 * static_cast<double>(k), 1e-18);
    EXPECT_NEAR(rows[k][5] / rows[1][5], static_cast<double>(k), 1e-3 * static_cast<double>(k));
  }
  EXPECT_LT(rows[4][5], 0.0); // the top support pushes down on a compressed block
  const fs::path alone = fs::temp_directory_path() /
                         ("fracsim_compression_alone_" + std::to_string(rank(MPI_COMM_WORLD)));
  ASSERT_EQ(runIn(alone, deck, MPI_COMM_SELF), 0);
  const auto reference = lastRow(alone / "results" / "compression" / "force_displacement.csv");
  for (int d = 1; d < 7; ++d) {
    const double scale = d < 4 ? 4.0e-6 : std::abs(reference[5]); // metres, then newtons
    EXPECT_NEAR(rows[4][d], reference[d], 1e-8 * scale) << "column " << d;
  }
}
