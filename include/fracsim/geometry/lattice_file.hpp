#pragma once
// The File geometry source's CSV contract (docs/deck-reference.md, "File geometry").

#include "fracsim/geometry/lattice.hpp"

#include <string>

namespace fracsim {

/// Reads nodes (`id,x,y,mass,inertia`) and links (`i,j,width[,eps_cr,psi_cr]`) CSV files into a
/// lattice without polygons; completeLattice() then fills the sections. Columns may come in any
/// order; blank lines and lines starting with '#' are skipped. Throws InputError naming the file
/// and line of a missing column, a bad number, a non-positive mass, inertia or width, a missing
/// or repeated node id, a dangling node id, a duplicate link or a zero-length link.
Lattice readLatticeFiles(const std::string& nodesPath, const std::string& linksPath);

/// Writes a lattice in the same CSV format, thresholds included when the lattice has them.
void writeLatticeFiles(const Lattice& lattice, const std::string& nodesPath,
                       const std::string& linksPath);

} // namespace fracsim
