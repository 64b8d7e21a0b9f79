#include "fracsim/model/input_deck.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/geometry/geometry_source.hpp"
#include "fracsim/io/output_settings.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/physics/parameter_lists.hpp"
#include "fracsim/time/time_settings.hpp"

#include <Teuchos_XMLParameterListHelpers.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fracsim {

Teuchos::RCP<Teuchos::ParameterList> fracsimValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList(kDeckRoot));
  valid->set("Geometry", geometryValidParameters());
  valid->set("Material", materialValidParameters());
  valid->set("Fracture", fractureValidParameters());
  valid->set("Contact", contactValidParameters());
  valid->set("Boundary Conditions", boundaryConditionsValidParameters());
  valid->set("Loads", loadsValidParameters());
  valid->set("Initial Conditions", initialConditionsValidParameters());
  valid->set("Time Integrator", timeIntegratorValidParameters());
  valid->set("Output", outputValidParameters());
  return valid;
}

Teuchos::RCP<Teuchos::ParameterList> readDeckFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot read the deck '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw InputError("cannot read the deck '" + path + "'");
  return readDeckText(text.str(), path);
}

Teuchos::RCP<Teuchos::ParameterList> readDeckText(const std::string& xml, const std::string& name) {
  try {
    return Teuchos::getParametersFromXmlString(xml);
  } catch (const std::exception& e) {
    // Teuchos' parser messages carry the line; keep them, prefixed by the file.
    throw InputError("the deck '" + name + "' is not a valid XML parameter list: " + e.what());
  }
}

void validateDeck(Teuchos::ParameterList& deck) {
  const auto valid = fracsimValidParameters();
  validateParameters(deck, *valid, kDeckRoot);
  fillDefaults(deck, *valid);
}

void writeDeckFile(const Teuchos::ParameterList& deck, const std::string& path) {
  const std::string temporary = path + ".tmp";
  Teuchos::writeParameterListToXmlFile(deck, temporary);
  std::filesystem::rename(temporary, path);
}

} // namespace fracsim
