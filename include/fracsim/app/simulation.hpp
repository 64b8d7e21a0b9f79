#pragma once
// The wiring of a run, top to bottom: deck -> model -> link system -> time loop -> outputs.
// Thin on purpose: each step lives in its own module.

#include <mpi.h>

#include <iosfwd>
#include <string>

namespace fracsim {

class FailureAgreement;

/// Reads, validates and runs the deck at `deckPath`; writes into the Output/Directory only when
/// everything succeeded. Returns the process exit status. Collective over `comm`. Rank 0 reports
/// the steps on `progress` when it is given, rewriting one line when `inPlace` (a terminal).
/// With `restartPath`, continues from that checkpoint of the same deck. With `agreement`, a
/// failure is agreed on before the run is undone (see FailureAgreement).
int runDeck(const std::string& deckPath, MPI_Comm comm, std::ostream& log,
            std::ostream* progress = nullptr, bool inPlace = false,
            const std::string& restartPath = "", FailureAgreement* agreement = nullptr);

/// The fracsim command line (--xml, --print-defaults, --help); returns the exit status.
/// MPI must be initialised.
int runCommandLine(int argc, char* argv[], std::ostream& out, std::ostream& err);

} // namespace fracsim
