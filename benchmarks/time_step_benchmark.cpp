// Whole time steps through the program on Voronoi lattices of about 1e4 and 1e5 cells (2 mm
// cells, a 2:1 block clamped along its bottom and kicked upwards at 1 cm/s: strains of order
// 3e-6, so fracture is checked at every step but nothing breaks), on however many MPI ranks it
// is started with. Each measurement runs the deck for N and for 2N steps and takes the
// difference, so that set-up and the final output do not count:
//   CentralDifference: link-steps per second for the whole explicit step (import of the ghosts,
//     link forces, update, energy bookkeeping), per run over all ranks; third argument 1 with
//     contact on (every cell may touch once links can break: the surface cells' import, the
//     Verlet candidates and their separation tests), 0 off;
//   EnergyDecaying: seconds per implicit step, Newton iterations per step and seconds per
//     iteration; third argument 0: the default linear solver (KLU2 on 1 rank, GMRES + block
//     Jacobi on 2), 1: GMRES preconditioned by point Jacobi (an implicit step's Jacobian is
//     dominated by its mass term; the default from 1 500 dofs on), 2: CG + MueLu, 3: GMRES +
//     MueLu, 4: KLU2 (one rank only; the default below 1 500 dofs).

#include "fracsim/app/simulation.hpp"
#include "fracsim/base/floating_point.hpp"

#include "mpi_benchmark_main.hpp"
#include <Tpetra_Core.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

/// The Time Integrator's Linear Solver list of each EnergyDecaying variant (empty: default).
std::string linearSolver(int variant) {
  if (variant == 1)
    return R"xml(<ParameterList name="Linear Solver">
      <Parameter name="Linear Solver Type" type="string" value="Belos"/>
      <ParameterList name="Linear Solver Types"><ParameterList name="Belos">
        <Parameter name="Solver Type" type="string" value="Pseudo Block GMRES"/>
        <ParameterList name="Solver Types"><ParameterList name="Pseudo Block GMRES">
          <Parameter name="Maximum Iterations" type="int" value="1000"/>
          <Parameter name="Num Blocks" type="int" value="200"/>
          <Parameter name="Convergence Tolerance" type="double" value="1e-9"/>
        </ParameterList></ParameterList></ParameterList></ParameterList>
      <Parameter name="Preconditioner Type" type="string" value="Ifpack2"/>
      <ParameterList name="Preconditioner Types"><ParameterList name="Ifpack2">
        <Parameter name="Prec Type" type="string" value="RELAXATION"/>
        <ParameterList name="Ifpack2 Settings">
          <Parameter name="relaxation: type" type="string" value="Jacobi"/>
        </ParameterList></ParameterList></ParameterList>
    </ParameterList>)xml";
  if (variant == 2 || variant == 3)
    return std::string(R"xml(<ParameterList name="Linear Solver">
      <Parameter name="Linear Solver Type" type="string" value="Belos"/>
      <ParameterList name="Linear Solver Types"><ParameterList name="Belos">)xml") +
           (variant == 2 ? R"xml(
        <Parameter name="Solver Type" type="string" value="Block CG"/>
        <ParameterList name="Solver Types"><ParameterList name="Block CG">
          <Parameter name="Maximum Iterations" type="int" value="2000"/>
        </ParameterList></ParameterList></ParameterList></ParameterList>)xml"
                         : R"xml(
        <Parameter name="Solver Type" type="string" value="Pseudo Block GMRES"/>
        <ParameterList name="Solver Types"><ParameterList name="Pseudo Block GMRES">
          <Parameter name="Maximum Iterations" type="int" value="1000"/>
          <Parameter name="Num Blocks" type="int" value="200"/>
          <Parameter name="Convergence Tolerance" type="double" value="1e-9"/>
        </ParameterList></ParameterList></ParameterList></ParameterList>)xml") +
           R"xml(
      <Parameter name="Preconditioner Type" type="string" value="MueLu"/>
      <ParameterList name="Preconditioner Types"><ParameterList name="MueLu">
        <Parameter name="coarse: type" type="string" value="RELAXATION"/>
        <Parameter name="verbosity" type="string" value="none"/>
      </ParameterList></ParameterList>
    </ParameterList>)xml";
  if (variant == 4)
    return R"xml(<ParameterList name="Linear Solver">
      <Parameter name="Linear Solver Type" type="string" value="Amesos2"/>
      <ParameterList name="Linear Solver Types"><ParameterList name="Amesos2">
        <Parameter name="Refactorization Policy" type="string" value="NoPivotOnRefactorization"/>
      </ParameterList></ParameterList>
      <Parameter name="Preconditioner Type" type="string" value="None"/>
    </ParameterList>)xml";
  return "";
}

std::string deck(int cells, const std::string& scheme, double dt, int steps, bool contact,
                 int solver = 0) {
  const double size = 0.002, height = size * std::sqrt(cells / 2.0), width = 2.0 * height;
  std::ostringstream text;
  text.precision(17);
  text << R"xml(<ParameterList name="fracsim">
  <ParameterList name="Geometry"><Parameter name="Type" type="string" value="Voronoi"/>
    <ParameterList name="Voronoi"><Parameter name="Domain" type="Array(double)" value="{0, 0, )xml"
       << width << ", " << height << R"xml(}"/>
      <Parameter name="Cell Size" type="double" value="0.002"/></ParameterList></ParameterList>
  <ParameterList name="Contact"><Parameter name="Enabled" type="bool" value=")xml"
       << (contact ? "true" : "false") << R"xml("/></ParameterList>
  <ParameterList name="Boundary Conditions"><ParameterList name="bottom">
    <Parameter name="Region" type="Array(double)" value="{0, 0, )xml"
       << width << R"xml(, 0.003}"/>
    <Parameter name="Dofs" type="string" value="u v psi"/></ParameterList></ParameterList>
  <ParameterList name="Initial Conditions"><ParameterList name="kick">
    <Parameter name="Region" type="Array(double)" value="{0, 0.003, )xml"
       << width << ", " << height << R"xml(}"/>
    <Parameter name="Velocity" type="Array(double)" value="{0.0, 0.01, 0.0}"/></ParameterList></ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value=")xml"
       << scheme << R"xml("/>
    <Parameter name="Time Step" type="double" value=")xml"
       << dt << R"xml("/>
    <Parameter name="Final Time" type="double" value=")xml"
       << dt * steps << R"xml("/>
    )xml"
       << linearSolver(solver) << R"xml(
  </ParameterList>
  <ParameterList name="Output"><Parameter name="Directory" type="string" value="results"/>
    <Parameter name="Interval" type="int" value="1000000000"/></ParameterList>
</ParameterList>
)xml";
  return text.str();
}

/// Wall time of a whole run of `steps` steps [s]; `iterations` gets the Newton iterations the
/// run reported (implicit schemes).
double timeRun(int cells, const std::string& scheme, double dt, int steps, bool contact,
               long* iterations = nullptr, int solver = 0) {
  const fs::path dir = fs::temp_directory_path() / ("fracsim_time_step_benchmark");
  if (rank() == 0) {
    fs::create_directories(dir);
    std::ofstream(dir / "deck.xml") << deck(cells, scheme, dt, steps, contact, solver);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const auto cwd = fs::current_path();
  fs::current_path(dir);
  std::ostringstream log;
  const auto start = std::chrono::steady_clock::now();
  fracsim::runDeck((dir / "deck.xml").string(), MPI_COMM_WORLD, log);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fs::current_path(cwd);
  if (iterations) {
    const std::string text = log.str();
    const auto at = text.rfind(": ", text.find(" Newton iterations in"));
    *iterations = at == std::string::npos ? 0 : std::stol(text.substr(at + 2));
  }
  double slowest = seconds;
  MPI_Allreduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return slowest;
}

void CentralDifference(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  const bool contact = state.range(2) != 0;
  const double links = 2.95 * cells; // Voronoi lattices have about 2.95 links per cell
  for (auto _ : state) {
    const double once = timeRun(cells, "Central Difference", 1e-7, steps, contact);
    const double twice = timeRun(cells, "Central Difference", 1e-7, 2 * steps, contact);
    state.SetIterationTime((twice - once) / steps);
  }
  state.counters["link_steps_per_second"] =
      benchmark::Counter(links, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["links"] = links;
}

void EnergyDecaying(benchmark::State& state) {
  const int cells = static_cast<int>(state.range(0)), steps = static_cast<int>(state.range(1));
  const int solver = static_cast<int>(state.range(2));
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (solver == 4 && ranks > 1) {
    state.SkipWithError("KLU2 runs on one rank only (Trilinos 13.2)");
    return;
  }
  long iterations = 0;
  double step = 0.0;
  for (auto _ : state) {
    const double once = timeRun(cells, "Energy Decaying", 1e-6, steps, true, nullptr, solver);
    const double twice =
        timeRun(cells, "Energy Decaying", 1e-6, 2 * steps, true, &iterations, solver);
    step = (twice - once) / steps;
    state.SetIterationTime(step);
  }
  const double perStep = static_cast<double>(iterations) / (2 * steps);
  state.counters["newton_iterations_per_step"] = perStep;
  state.counters["iteration_s"] = perStep > 0.0 ? step / perStep : 0.0;
  state.counters["links"] = 2.95 * cells;
}

BENCHMARK(CentralDifference)
    ->Args({10000, 2000, 0})
    ->Args({10000, 2000, 1})
    ->Args({100000, 200, 0})
    ->Args({100000, 200, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(EnergyDecaying)
    ->Args({300, 20, 4})
    ->Args({300, 20, 1})
    ->Args({300, 20, 3})
    ->Args({1000, 20, 4})
    ->Args({1000, 20, 1})
    ->Args({1000, 20, 3})
    ->Args({3000, 10, 4})
    ->Args({3000, 10, 1})
    ->Args({3000, 10, 3})
    ->Args({10000, 5, 4})
    ->Args({10000, 5, 0})
    ->Args({10000, 5, 2})
    ->Args({10000, 5, 3})
    ->Args({34000, 2, 4})
    ->Args({34000, 2, 0})
    ->Args({34000, 2, 2})
    ->Args({34000, 2, 3})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(EnergyDecaying)
    ->Args({100000, 1, 0})
    ->Args({100000, 1, 2})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
  fracsim::flushSubnormalsToZero(); // as the fracsim program runs
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  fracsim::benchmarks::runOnAllRanks(argc, argv);
  return 0;
}
