#include "fracsim/io/deck_fingerprint.hpp"

#include "fracsim/base/fnv1a.hpp"

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace fracsim {

namespace {

/// One line per parameter, sorted by name, sublists nested in braces; numbers to 17 digits.
void writeCanonical(const Teuchos::ParameterList& list, std::ostream& out) {
  std::vector<std::string> names;
  for (auto it = list.begin(); it != list.end(); ++it)
    names.push_back(list.name(it));
  std::sort(names.begin(), names.end());
  for (const auto& name : names) {
    const Teuchos::ParameterEntry& entry = list.getEntry(name);
    if (entry.isList()) {
      out << name << " {\n";
      writeCanonical(Teuchos::getValue<Teuchos::ParameterList>(entry), out);
      out << "}\n";
      continue;
    }
    out << name << " : " << entry.getAny(false).typeName() << " = ";
    if (entry.isType<double>()) {
      out << Teuchos::getValue<double>(entry);
    } else if (entry.isType<Teuchos::Array<double>>()) {
      // Teuchos prints arrays with 6 digits whatever the stream says.
      for (const double value : Teuchos::getValue<Teuchos::Array<double>>(entry))
        out << value << ' ';
    } else {
      out << entry.getAny(false);
    }
    out << '\n';
  }
}

} // namespace

std::vector<ListFingerprint> deckFingerprint(const Teuchos::ParameterList& deck) {
  std::vector<ListFingerprint> fingerprint;
  for (const char* name : {"Geometry", "Material", "Fracture", "Contact", "Boundary Conditions",
                           "Loads", "Initial Conditions", "Time Integrator"}) {
    std::ostringstream text;
    text << std::setprecision(17);
    if (deck.isSublist(name))
      writeCanonical(deck.sublist(name), text);
    else
      text << "(absent)";
    Fnv1a hash;
    hash.addText(text.str());
    fingerprint.emplace_back(name, hash.value());
  }
  return fingerprint;
}

std::vector<std::string> differingLists(const std::vector<ListFingerprint>& expected,
                                        const std::vector<ListFingerprint>& actual) {
  std::vector<std::string> differing;
  for (const auto& list : expected)
    if (std::find(actual.begin(), actual.end(), list) == actual.end())
      differing.push_back(list.first);
  for (const auto& list : actual) {
    const bool known = std::any_of(expected.begin(), expected.end(),
                                   [&](const ListFingerprint& e) { return e.first == list.first; });
    if (!known)
      differing.push_back(list.first);
  }
  return differing;
}

} // namespace fracsim
