#include "fracsim/model/input_deck.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/geometry/geometry_source.hpp"
#include "fracsim/io/output_settings.hpp"
#include "fracsim/loads/conditions.hpp"
#include "fracsim/model/deck_text.hpp"
#include "fracsim/model/ensemble_settings.hpp"
#include "fracsim/parallel/rebalancing.hpp"
#include "fracsim/physics/parameter_lists.hpp"
#include "fracsim/time/time_settings.hpp"

#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Teuchos_XMLParameterListReader.hpp>

#include <filesystem>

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
  valid->set("Rebalancing", rebalancingValidParameters());
  // Through sublist(): set() drops the doc string of a list, which marks this one optional.
  valid->sublist("Ensemble", false,
                 kOptional + "Runs the deck as an ensemble of realisations with shifted seeds, "
                             "split over the ranks (docs/running.md, \"Ensembles\"); left out: "
                             "one run") = ensembleValidParameters();
  return valid;
}

Teuchos::RCP<Teuchos::ParameterList> readDeckFile(const std::string& path) {
  return readDeckText(readInputFile(path, "the deck"), path);
}

Teuchos::RCP<Teuchos::ParameterList> readDeckText(const std::string& xml, const std::string& name) {
  const std::string text = withoutByteOrderMark(xml);
  checkDeckShape(text, name);
  Teuchos::XMLObject tree;
  try {
    tree = Teuchos::StringInputSource(text).getObject();
  } catch (const std::exception& e) {
    // Teuchos' parser messages carry the line; keep them (without its source location).
    throw InputError("the deck '" + name +
                     "' is not a valid XML parameter list: " + teuchosMessage(e.what()));
  }
  // The raw strings first: Teuchos reads numbers by their prefix and keeps the last of two
  // parameters of one name.
  if (tree.getTag() == "ParameterList")
    checkDeckValues(tree, kDeckRoot);
  try {
    Teuchos::XMLParameterListReader reader;
    reader.setAllowsDuplicateSublists(false);
    auto deck = Teuchos::parameterList();
    deck->setParameters(reader.toParameterList(tree));
    return deck;
  } catch (const std::exception& e) {
    throw InputError("the deck '" + name +
                     "' is not a valid XML parameter list: " + teuchosMessage(e.what()));
  }
}

void validateDeck(Teuchos::ParameterList& deck) {
  if (deck.isSublist("Calibration"))
    throw InputError(kDeckRoot + "/Calibration: this is a calibration deck; run it with "
                                 "\"fracsim calibrate --xml=DECK\" (docs/calibration.md)");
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
