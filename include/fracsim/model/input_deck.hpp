#pragma once
// The input deck: one Teuchos XML parameter list named "fracsim" (docs/deck-reference.md).

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_RCP.hpp>

#include <string>

namespace fracsim {

/// Name of the deck's root list, and the first element of every parameter path in messages.
inline const std::string kDeckRoot = "fracsim";

/// The whole valid deck, assembled from each component's own valid parameters.
Teuchos::RCP<Teuchos::ParameterList> fracsimValidParameters();

/// Reads an XML deck; InputError naming the file when it cannot be read or parsed.
Teuchos::RCP<Teuchos::ParameterList> readDeckFile(const std::string& path);

/// Parses the text of an XML deck; InputError naming `name` (the deck's file) when it is not
/// a valid XML parameter list.
Teuchos::RCP<Teuchos::ParameterList> readDeckText(const std::string& xml, const std::string& name);

/// Validates a deck against fracsimValidParameters() and fills in every default; InputError
/// naming the full parameter path otherwise.
void validateDeck(Teuchos::ParameterList& deck);

/// Writes a validated deck as XML (atomically: a temporary file, then a rename).
void writeDeckFile(const Teuchos::ParameterList& deck, const std::string& path);

} // namespace fracsim
