#include "fracsim/app/simulation.hpp"

#include "fracsim/geometry/geometry_source.hpp"
#include "fracsim/input_error.hpp"
#include "fracsim/io/field_writer.hpp"
#include "fracsim/io/histories.hpp"
#include "fracsim/io/input_deck.hpp"
#include "fracsim/io/output_directory.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/parallel/partition.hpp"

#include <Teuchos_CommandLineProcessor.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace fracsim {

Model setUpModel(Teuchos::ParameterList deck, const std::string& deckDirectory) {
  validateDeck(deck);
  Model model;
  model.material = readMaterial(deck.sublist("Material"));
  model.fracture = readFractureParameters(deck.sublist("Fracture"));
  model.contact = readContactParameters(deck.sublist("Contact"));
  model.lattice = buildLattice(deck.sublist("Geometry"), kDeckRoot + "/Geometry",
                               model.material.density, deckDirectory);
  model.conditions = readConditions(deck, model.lattice, kDeckRoot);
  model.time = readTimeSettings(deck.sublist("Time Integrator"), kDeckRoot + "/Time Integrator");
  model.output = readOutputSettings(deck.sublist("Output"), model.lattice, kDeckRoot + "/Output");
  model.deck = std::move(deck);
  model.deck.setName(kDeckRoot);
  return model;
}

namespace {

/// The velocities of the initial conditions (later conditions override earlier ones), u v psi
/// per node.
std::vector<double> initialVelocity(const Model& model) {
  std::vector<double> velocity(3 * static_cast<std::size_t>(model.lattice.numNodes()), 0.0);
  for (const auto& initial : model.conditions.initialVelocities)
    for (int node : initial.nodes)
      for (int d = 0; d < 3; ++d)
        velocity[3 * node + d] = initial.velocity[d];
  return velocity;
}

/// Writes the state at t = 0: fields, the first energy and tracked rows, and the link table.
void writeInitialState(const Model& model, const OutputDirectory& directory, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const Lattice& lattice = model.lattice;
  const auto ownedNodes = blockOfNodes(lattice.numNodes(), rank, size);
  const auto ownedLinks = linksOfOwnedNodes(lattice, ownedNodes);
  const auto velocity = initialVelocity(model);

  FieldStep step;
  step.time = 0.0;
  step.displacement.assign(3 * ownedNodes.size(), 0.0);
  step.damage.assign(ownedNodes.size(), 0.0);
  step.linkBroken.assign(ownedLinks.size(), 0);
  for (int node : ownedNodes)
    step.velocity.insert(step.velocity.end(), velocity.begin() + 3 * node,
                         velocity.begin() + 3 * node + 3);
  FieldWriter fields(comm, directory.file("fields.h5"), directory.file("fields.xdmf"), lattice,
                     ownedNodes, ownedLinks);
  fields.write(step);

  EnergyTerms energy;
  for (int c = 0; c < lattice.numNodes(); ++c) {
    const double* v = &velocity[3 * c];
    energy.kinetic += 0.5 * (lattice.mass[c] * (v[0] * v[0] + v[1] * v[1]) +
                             lattice.rotaryInertia[c] * v[2] * v[2]);
  }
  EnergyHistory(directory.file("energy.csv"), rank == 0).write(0.0, energy);
  TrackedHistory tracked(directory.file("tracked.csv"), rank == 0);
  for (int node : model.output.trackedNodes)
    tracked.write(0.0, node, 0.0, 0.0, 0.0);
  if (rank == 0) {
    writeLinkStates(directory.file("links.csv"), lattice,
                    std::vector<int>(static_cast<std::size_t>(lattice.numLinks()), 0),
                    std::vector<double>(static_cast<std::size_t>(lattice.numLinks()), 0.0));
    writeDeckFile(model.deck, directory.file("deck.xml"));
  }
}

int rankOf(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

} // namespace

int runDeck(const std::string& deckPath, MPI_Comm comm, std::ostream& log) {
  const bool root = rankOf(comm) == 0;
  const auto start = std::chrono::steady_clock::now();
  const auto deck = readDeckFile(deckPath);
  const std::string deckDirectory = std::filesystem::path(deckPath).parent_path().string();
  const Model model = setUpModel(*deck, deckDirectory.empty() ? "." : deckDirectory);
  const double setUpSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (root)
    log << "fracsim: " << deckPath << ": " << model.lattice.numNodes() << " cells, "
        << model.lattice.numLinks() << " links ("
        << model.deck.sublist("Geometry").get<std::string>("Type") << " geometry, built in "
        << setUpSeconds << " s)\n";

  OutputDirectory directory(model.output.directory, kDeckRoot + "/Output/Directory", comm);
  writeInitialState(model, directory, comm);
  directory.commit();
  if (root)
    log << "fracsim: wrote the lattice and the state at t = 0 to " << directory.directory() << "/\n"
        << "fracsim: the time integrators are not implemented yet, so no time step was taken\n";
  return 0;
}

int runCommandLine(int argc, char* argv[], std::ostream& out, std::ostream& err) {
  Teuchos::CommandLineProcessor cli(false, true, false);
  cli.setDocString("fracsim: dynamic failure of concrete with a lattice of Reissner beams "
                   "between rigid Voronoi cells.\nUsage: fracsim --xml=DECK.xml");
  std::string deckPath;
  bool printDefaults = false;
  std::string format = "text";
  cli.setOption("xml", &deckPath, "the input deck, a Teuchos XML parameter list (required)");
  cli.setOption("print-defaults", "no-print-defaults", &printDefaults,
                "print every valid parameter with its default and documentation, then exit");
  cli.setOption("format", &format, "format of --print-defaults: text or markdown");
  const auto status = cli.parse(argc, argv, &err);
  if (status == Teuchos::CommandLineProcessor::PARSE_HELP_PRINTED)
    return 0;
  if (status != Teuchos::CommandLineProcessor::PARSE_SUCCESSFUL) {
    err << "fracsim: error: bad command line (see fracsim --help)\n";
    return 2;
  }
  const bool root = rankOf(MPI_COMM_WORLD) == 0;
  if (printDefaults) {
    if (format != "text" && format != "markdown") {
      if (root)
        err << "fracsim: error: --format must be text or markdown, not \"" << format << "\"\n";
      return 2;
    }
    if (root && format == "markdown")
      printParametersMarkdown(*fracsimValidParameters(), kDeckRoot, out);
    if (root && format == "text")
      fracsimValidParameters()->print(
          out, Teuchos::ParameterList::PrintOptions().showDoc(true).indent(2).showTypes(true));
    return 0;
  }
  if (deckPath.empty()) {
    if (root)
      err << "fracsim: error: --xml=FILE is required (see fracsim --help)\n";
    return 2;
  }
  try {
    return runDeck(deckPath, MPI_COMM_WORLD, out);
  } catch (const InputError& e) {
    if (root)
      err << "fracsim: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    if (root)
      err << "fracsim: internal error: " << e.what() << "\n";
    return 3;
  }
}

} // namespace fracsim
