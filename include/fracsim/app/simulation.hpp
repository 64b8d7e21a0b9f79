#pragma once
// The wiring of a run, top to bottom: deck -> lattice -> conditions -> outputs. Thin on purpose:
// each step lives in its own module.

#include "fracsim/geometry/lattice.hpp"
#include "fracsim/io/output_settings.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/physics/contact.hpp"
#include "fracsim/physics/fracture.hpp"
#include "fracsim/physics/material.hpp"
#include "fracsim/time/integrator_parameters.hpp"

#include <Teuchos_ParameterList.hpp>

#include <mpi.h>

#include <iosfwd>
#include <string>

namespace fracsim {

/// Everything a run needs, resolved from a validated deck.
struct Model {
  Teuchos::ParameterList deck; ///< the deck as validated, every default filled in
  Material material;
  FractureParameters fracture;
  ContactParameters contact;
  Lattice lattice;
  Conditions conditions;
  TimeSettings time;
  OutputSettings output;
};

/// Validates `deck` and resolves it into a model (relative geometry files resolve against
/// `deckDirectory`). Throws InputError naming the parameter path or file line at fault.
Model setUpModel(Teuchos::ParameterList deck, const std::string& deckDirectory);

/// Reads, validates and runs the deck at `deckPath`; writes into the Output/Directory only when
/// everything succeeded. Returns the process exit status. Collective over `comm`. Rank 0 reports
/// the steps on `progress` when it is given, rewriting one line when `inPlace` (a terminal).
/// With `restartPath`, continues from that checkpoint of the same deck.
int runDeck(const std::string& deckPath, MPI_Comm comm, std::ostream& log,
            std::ostream* progress = nullptr, bool inPlace = false,
            const std::string& restartPath = "");

/// The fracsim command line (--xml, --print-defaults, --help); returns the exit status.
/// MPI must be initialised.
int runCommandLine(int argc, char* argv[], std::ostream& out, std::ostream& err);

} // namespace fracsim
