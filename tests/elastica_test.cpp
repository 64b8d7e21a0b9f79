// Large rotations of a chain of Reissner links (File geometry) solved by Newton through NOX,
// against the elastica computed here by shooting: the cantilever under a dead tip load
// (Mattiasson's problem) and the cantilever rolled into a circle by an end moment. Also:
// quadratic convergence, and the same answer on 1 and 2 ranks.

#include "fracsim/geometry/lattice_file.hpp"
#include "fracsim/parallel/link_system.hpp"
#include "fracsim/parallel/partition.hpp"
#include "fracsim/solvers/nonlinear_solver.hpp"
#include "fracsim/solvers/static_problem.hpp"

#include "test_support.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fracsim;

namespace {

constexpr double kLength = 1.0, kWidth = 0.01, kThickness = 1.0, kYoung = 2.0e11;
constexpr double kBending = kYoung * kThickness * kWidth * kWidth * kWidth / 12.0; // EI

/// Tip displacement (u, v) and rotation of the inextensible elastica of a cantilever under a
/// dead tip load P (perpendicular to the undeformed axis), with load = P L^2 / EI: shooting on
/// theta'(0) so that theta'(L) = 0 for theta'' = -load cos(theta), RK4 with 4000 steps.
std::array<double, 3> elasticaTip(double load) {
  auto integrate = [load](double curvature0, std::array<double, 3>* tip) {
    const int steps = 4000;
    const double h = 1.0 / steps;
    double theta = 0.0, kappa = curvature0, x = 0.0, y = 0.0;
    auto rhs = [load](double th, double ka) {
      return std::array<double, 4>{ka, -load * std::cos(th), std::cos(th), std::sin(th)};
    };
    for (int i = 0; i < steps; ++i) {
      const auto k1 = rhs(theta, kappa);
      const auto k2 = rhs(theta + 0.5 * h * k1[0], kappa + 0.5 * h * k1[1]);
      const auto k3 = rhs(theta + 0.5 * h * k2[0], kappa + 0.5 * h * k2[1]);
      const auto k4 = rhs(theta + h * k3[0], kappa + h * k3[1]);
      theta += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
      kappa += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
      x += h / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]);
      y += h / 6 * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]);
    }
    if (tip)
      *tip = {x - 1.0, y, theta};
    return kappa;
  };
  double lo = 0.0, hi = load; // theta'(L) < 0 at lo, >= 0 at hi
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (integrate(mid, nullptr) > 0.0 ? hi : lo) = mid;
  }
  std::array<double, 3> tip;
  integrate(0.5 * (lo + hi), &tip);
  return tip;
}

/// A straight chain of `links` links along x, written and read back as File geometry.
Lattice chain(int links) {
  Lattice lattice;
  const double segment = kLength / links, mass = 1.0;
  for (int n = 0; n <= links; ++n) {
    lattice.nucleus.push_back({n * segment, 0.0});
    lattice.mass.push_back(mass);
    lattice.rotaryInertia.push_back(mass * segment * segment);
  }
  for (int k = 0; k < links; ++k) {
    lattice.linkNode1.push_back(k);
    lattice.linkNode2.push_back(k + 1);
    lattice.facetLength.push_back(kWidth);
  }
  const auto dir =
      std::filesystem::temp_directory_path() / ("fracsim_elastica_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  writeLatticeFiles(lattice, (dir / "nodes.csv").string(), (dir / "links.csv").string());
  Lattice read = readLatticeFiles((dir / "nodes.csv").string(), (dir / "links.csv").string());
  std::filesystem::remove_all(dir);
  completeLattice(read, kThickness, 0.0, true);
  return read;
}

struct ChainResult {
  std::array<double, 3> tip{}; ///< u, v, psi of the last node
  std::vector<int> iterations;
  std::vector<std::vector<double>> histories, updates;
  std::vector<double> displacement; ///< every dof, by global dof
};

/// Clamps node 0 and loads the last node with `tipLoad` (fx, fy, moment) in `steps` equal
/// increments, each solved by Newton from the previous solution.
ChainResult solveChain(int links, std::array<double, 3> tipLoad, int steps,
                       const Teuchos::RCP<const Comm>& comm) {
  const Lattice lattice = chain(links);
  const Material material{kYoung, kYoung / 2.6, 1.0, 1.0};
  const auto owner = coordinateBisection(lattice, comm->getSize());
  LinkSystem system(lattice, material, owner, comm);
  std::vector<char> constrained(3 * lattice.numNodes(), 0);
  constrained[0] = constrained[1] = constrained[2] = 1;
  system.setConstrainedDofs(constrained, system.typicalStiffness());
  NonlinearSolver solver(system, Teuchos::ParameterList(), Teuchos::ParameterList(),
                         NewtonSettings{}, "test");
  solver.setConstrainedDofs(constrained);
  StaticProblem problem(system);
  Vector x(system.ownedMap()), prescribed(system.ownedMap());
  ChainResult result;
  const GlobalOrdinal tipDof = 3 * static_cast<GlobalOrdinal>(links);
  for (int step = 1; step <= steps; ++step) {
    const double lambda = static_cast<double>(step) / steps;
    problem.externalForce().putScalar(0.0);
    for (int d = 0; d < 3; ++d)
      if (system.ownedMap()->isNodeGlobalElement(tipDof + d))
        problem.externalForce().replaceGlobalValue(tipDof + d, lambda * tipLoad[d]);
    const SolveReport report = solver.solve(problem, x, prescribed);
    EXPECT_TRUE(report.converged) << "step " << step;
    result.iterations.push_back(report.iterations);
    result.histories.push_back(report.residualNorms);
    result.updates.push_back(report.updateNorms);
  }
  // Every rank gathers the whole displacement (small problem).
  std::vector<double> local(3 * lattice.numNodes(), 0.0);
  const auto view = x.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t i = 0; i < system.ownedNodes().size(); ++i)
    for (int d = 0; d < 3; ++d)
      local[3 * system.ownedNodes()[i] + d] = view(3 * i + d, 0);
  result.displacement.resize(local.size());
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                     result.displacement.data());
  for (int d = 0; d < 3; ++d)
    result.tip[d] = result.displacement[3 * links + d];
  return result;
}

Teuchos::RCP<const Comm> world() {
  return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
}
Teuchos::RCP<const Comm> self() {
  return Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
}

} // namespace

TEST(Elastica, ShootingReferenceAgreesWithMattiassonsTable) {
  // Mattiasson (1981), tip of a cantilever under a dead tip load: (L - x)/L, y/L.
  const double table[4][3] = {
      {1, 0.05643, 0.30172}, {2, 0.16064, 0.49346}, {5, 0.38763, 0.71379}, {10, 0.55500, 0.81061}};
  for (const auto& row : table) {
    const auto tip = elasticaTip(row[0]);
    EXPECT_NEAR(-tip[0], row[1], 1e-5) << "PL^2/EI = " << row[0];
    EXPECT_NEAR(tip[1], row[2], 1e-5) << "PL^2/EI = " << row[0];
  }
}

TEST(Elastica, ChainUnderDeadTipLoadConvergesToTheElastica) {
  for (double load : {1.0, 2.0, 5.0, 10.0}) {
    const auto reference = elasticaTip(load);
    const double P = load * kBending / (kLength * kLength);
    double previousError = 1e300;
    for (int links : {10, 20, 40}) {
      const ChainResult result = solveChain(links, {0.0, P, 0.0}, 10, world());
      const double error = std::hypot(result.tip[0] - reference[0], result.tip[1] - reference[1]) /
                           std::hypot(reference[0], reference[1]);
      EXPECT_LT(error, previousError) << "refining must reduce the error, " << links << " links";
      previousError = error;
      if (links == 40) {
        EXPECT_LT(std::abs(result.tip[0] - reference[0]) / std::abs(reference[0]), 0.01) << load;
        EXPECT_LT(std::abs(result.tip[1] - reference[1]) / std::abs(reference[1]), 0.01) << load;
        EXPECT_LT(std::abs(result.tip[2] - reference[2]) / std::abs(reference[2]), 0.01) << load;
        if (world()->getRank() == 0)
          std::printf(
              "PL^2/EI = %4.1f, 40 links: u/L %.5f (elastica %.5f), v/L %.5f (elastica %.5f), "
              "Newton iterations per step %d..%d\n",
              load, result.tip[0], reference[0], result.tip[1], reference[1],
              *std::min_element(result.iterations.begin(), result.iterations.end()),
              *std::max_element(result.iterations.begin(), result.iterations.end()));
      }
    }
  }
}

TEST(Elastica, EndMomentRollsTheChainIntoACircle) {
  const double moment = 2.0 * M_PI * kBending / kLength;
  const ChainResult result = solveChain(40, {0.0, 0.0, moment}, 20, world());
  // The tip returns to the root: x = L + u = 0, y = v = 0, and turns by 2 pi.
  EXPECT_LT(std::hypot(kLength + result.tip[0], result.tip[1]), 1e-2 * kLength);
  EXPECT_NEAR(result.tip[2], 2.0 * M_PI, 1e-6);
}

TEST(Elastica, NewtonConvergesQuadratically) {
  const double P = 5.0 * kBending / (kLength * kLength);
  const ChainResult result = solveChain(40, {0.0, P, 0.0}, 5, world());
  for (std::size_t step = 0; step < result.histories.size(); ++step) {
    const auto& residuals = result.histories[step];
    const auto& updates = result.updates[step];
    if (world()->getRank() == 0) {
      std::printf("step %zu, ||r||:", step + 1);
      for (double r : residuals)
        std::printf(" %.2e", r);
      std::printf("\n        ||dx||:");
      for (double u : updates)
        std::printf(" %.2e", u);
      std::printf("\n");
    }
    // Quadratic convergence: the error e_k ~ ||dx_k|| obeys e_{k+1} ~ C e_k^2, so the rate
    // log(e_{k+1}/e_k) / log(e_k/e_{k-1}) reaches 2 before round-off (1e-14 of ||x||) stops it.
    double bestRate = 0.0;
    for (std::size_t k = 1; k + 1 < updates.size(); ++k)
      if (updates[k + 1] > 1e-14 && updates[k + 1] < updates[k] && updates[k] < updates[k - 1])
        bestRate = std::max(bestRate, std::log(updates[k + 1] / updates[k]) /
                                          std::log(updates[k] / updates[k - 1]));
    EXPECT_GT(bestRate, 1.8) << "step " << step + 1;
    EXPECT_LE(updates.size(), 12u);
  }
}

TEST(Elastica, OneAndTwoRanksGiveTheSameDisplacements) {
  const double P = 10.0 * kBending / (kLength * kLength);
  const ChainResult distributed = solveChain(40, {0.0, P, 0.0}, 10, world());
  const ChainResult alone = solveChain(40, {0.0, P, 0.0}, 10, self());
  double difference = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < alone.displacement.size(); ++i) {
    difference =
        std::max(difference, std::abs(distributed.displacement[i] - alone.displacement[i]));
    norm = std::max(norm, std::abs(alone.displacement[i]));
  }
  EXPECT_LT(difference, 1e-10 * norm) << "on " << world()->getSize() << " ranks";
}

TEST(CriticalStep, LinkByLinkGershgorinBoundIsTheAssembledStiffnessOne) {
  // The explicit scheme's critical step comes from the Gershgorin bound of M^-1/2 K0 M^-1/2,
  // computed link by link so that K0 is never assembled; the assembled K0 must give the same.
  const Lattice lattice = fracsim::testing::voronoiLattice({0.0, 0.0, 0.06, 0.03}, 0.002);
  const auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_WORLD));
  LinkSystem system(lattice, Material{3.0e10, 1.25e10, 2400.0, 1.0},
                    coordinateBisection(lattice, comm->getSize()), comm);
  std::vector<char> constrained(3 * static_cast<std::size_t>(lattice.numNodes()), 0);
  for (int n = 0; n < lattice.numNodes(); ++n)
    if (lattice.nucleus[n].y < 0.003)
      constrained[3 * n] = constrained[3 * n + 1] = 1; // psi stays free: mixed rows
  system.setConstrainedDofs(constrained, system.typicalStiffness());
  const double bound = system.initialStiffnessGershgorinBound();

  auto k0 = system.createMatrix();
  Vector zero(system.ownedMap()), force(system.ownedMap());
  system.internalForceAndTangent(zero, force, *k0);
  auto massOf = [&](GlobalOrdinal dof) {
    const int node = static_cast<int>(dof / 3);
    return dof % 3 == 2 ? lattice.rotaryInertia[node] : lattice.mass[node];
  };
  const auto K = k0->getLocalMatrixHost();
  const auto& rows = *system.ownedMap();
  const auto& columns = *k0->getColMap();
  double assembled = 0.0;
  for (LocalOrdinal row = 0; row < static_cast<LocalOrdinal>(K.numRows()); ++row) {
    const GlobalOrdinal r = rows.getGlobalElement(row);
    if (constrained[r])
      continue;
    double sum = 0.0;
    for (auto e = K.graph.row_map(row); e < K.graph.row_map(row + 1); ++e) {
      const GlobalOrdinal c = columns.getGlobalElement(K.graph.entries(e));
      if (!constrained[c])
        sum += std::abs(K.values(e)) / std::sqrt(massOf(r) * massOf(c));
    }
    assembled = std::max(assembled, sum);
  }
  double global = 0.0;
  Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, 1, &assembled, &global);
  EXPECT_GT(bound, 0.0);
  EXPECT_NEAR(bound, global, 1e-12 * global);
}
