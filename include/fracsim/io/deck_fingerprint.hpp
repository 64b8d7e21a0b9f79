#pragma once
// The fingerprint of what in a deck defines a run's state: a checkpoint carries its deck's, and a
// restart under a deck with another one is refused, naming the lists that differ.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace Teuchos {
class ParameterList;
} // namespace Teuchos

namespace fracsim {

/// One list of the deck and the hash of its text.
using ListFingerprint = std::pair<std::string, std::uint64_t>;

/// The lists of a deck that define the state (Geometry, Material, Fracture, Contact, Boundary
/// Conditions, Loads, Initial Conditions, Time Integrator; not Output), each with the FNV-1a hash
/// of its canonical text: parameters sorted by name, with their types and values to the last
/// digit. `deck` is the validated deck, every default filled in, so that a default written out
/// gives the fingerprint of the default left out.
std::vector<ListFingerprint> deckFingerprint(const Teuchos::ParameterList& deck);

/// The lists whose fingerprints differ between `expected` and `actual` (absent from either:
/// different too), in the order of `expected`.
std::vector<std::string> differingLists(const std::vector<ListFingerprint>& expected,
                                        const std::vector<ListFingerprint>& actual);

} // namespace fracsim
