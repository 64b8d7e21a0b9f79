#include "fracsim/loads/conditions.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/geometry/dof_numbering.hpp"
#include "fracsim/loads/region.hpp"

#include <algorithm>
#include <sstream>

namespace fracsim {

namespace {

/// A sublist of "Time Function" parameters, or the constant 1 when the list has none.
TimeFunction readOptionalTimeFunction(const Teuchos::ParameterList& list, const std::string& path) {
  if (!list.isSublist("Time Function"))
    return TimeFunction();
  return TimeFunction::fromParameters(list.sublist("Time Function"), path + "/Time Function");
}

std::array<double, 3> triple(const Teuchos::ParameterList& list, const std::string& name) {
  const auto values = doubleArray(list, name);
  return {values[0], values[1], values[2]};
}

} // namespace

std::array<bool, 3> parseDofs(const std::string& text, const std::string& path) {
  std::array<bool, 3> dofs{false, false, false};
  std::istringstream words(text);
  std::string word;
  bool any = false;
  while (words >> word) {
    const int index = word == "u" ? 0 : word == "v" ? 1 : word == "psi" ? 2 : -1;
    if (index < 0)
      throw InputError(path + ": unknown dof \"" + word + "\" (the dofs are u, v and psi)");
    if (dofs[index])
      throw InputError(path + ": dof \"" + word + "\" appears twice");
    dofs[index] = any = true;
  }
  if (!any)
    throw InputError(path + ": names no dof (write e.g. \"u v psi\")");
  return dofs;
}

Teuchos::ParameterList boundaryConditionsValidParameters() {
  Teuchos::ParameterList list("Boundary Conditions");
  Teuchos::ParameterList& condition =
      list.sublist("<condition name>", false, "One sublist per condition, any name");
  declareRegionParameters(condition);
  condition.set("Dofs", std::string("u v psi"),
                "The constrained dofs, among u, v and psi, separated by spaces");
  declareDouble(condition, "Displacement", 0.0,
                "Prescribed value of each constrained dof, times the Time Function [m or rad]; "
                "0 fixes them",
                anyNumber());
  condition.set("Time Function", TimeFunction::validParameters());
  return list;
}

Teuchos::ParameterList loadsValidParameters() {
  Teuchos::ParameterList list("Loads");
  Teuchos::ParameterList& load =
      list.sublist("<load name>", false, "One sublist per load, any name");
  declareRegionParameters(load);
  declareDoubleArray(load, "Total Force", {0.0, -1.0e5, 0.0},
                     kRequired + "{fx [N], fy [N], moment [N m]} shared equally by the selected "
                                 "nodes, times the Time Function",
                     anyNumber(), 3);
  load.set("Time Function", TimeFunction::validParameters());
  return list;
}

Teuchos::ParameterList initialConditionsValidParameters() {
  Teuchos::ParameterList list("Initial Conditions");
  Teuchos::ParameterList& condition =
      list.sublist("<condition name>", false, "One sublist per condition, any name");
  declareRegionParameters(condition);
  declareDoubleArray(condition, "Velocity", {0.0, 0.0, 0.0},
                     kRequired + "{vx [m/s], vy [m/s], omega [rad/s]} of each selected node",
                     anyNumber(), 3);
  return list;
}

Conditions readConditions(const Teuchos::ParameterList& deck, const Lattice& lattice,
                          const std::string& path) {
  Conditions conditions;
  auto forEachSublist = [&](const std::string& listName, auto&& read) {
    if (!deck.isSublist(listName))
      return;
    const auto& list = deck.sublist(listName);
    for (auto it = list.begin(); it != list.end(); ++it)
      if (list.entry(it).isList())
        read(list.name(it), list.sublist(list.name(it)),
             path + "/" + listName + "/" + list.name(it));
  };
  forEachSublist(
      "Boundary Conditions",
      [&](const std::string& name, const Teuchos::ParameterList& item, const std::string& where) {
        DirichletCondition condition;
        condition.name = name;
        condition.nodes = selectNodes(readRegion(item, where), lattice, where);
        condition.dofs = parseDofs(item.get<std::string>("Dofs"), where + "/Dofs");
        condition.displacement = item.get<double>("Displacement");
        condition.function = readOptionalTimeFunction(item, where);
        conditions.dirichlet.push_back(std::move(condition));
      });
  forEachSublist("Loads", [&](const std::string& name, const Teuchos::ParameterList& item,
                              const std::string& where) {
    NodalLoad load;
    load.name = name;
    load.nodes = selectNodes(readRegion(item, where), lattice, where);
    load.totalForce = triple(item, "Total Force");
    load.function = readOptionalTimeFunction(item, where);
    conditions.loads.push_back(std::move(load));
  });
  forEachSublist(
      "Initial Conditions",
      [&](const std::string& name, const Teuchos::ParameterList& item, const std::string& where) {
        InitialVelocity initial;
        initial.name = name;
        initial.nodes = selectNodes(readRegion(item, where), lattice, where);
        initial.velocity = triple(item, "Velocity");
        conditions.initialVelocities.push_back(std::move(initial));
      });
  return conditions;
}

} // namespace fracsim

namespace fracsim {

std::vector<char> constrainedDofs(const Conditions& conditions, int numNodes) {
  std::vector<char> constrained(3 * static_cast<std::size_t>(numNodes), 0);
  for (const auto& condition : conditions.dirichlet)
    for (int node : condition.nodes)
      for (int d = 0; d < 3; ++d)
        if (condition.dofs[d])
          constrained[3 * static_cast<std::size_t>(node) + d] = 1;
  return constrained;
}

OwnedConditions::OwnedConditions(const Conditions& conditions, const std::vector<int>& ownedNodes,
                                 int numNodes)
    : conditions_(conditions) {
  std::vector<int> ownedRow(static_cast<std::size_t>(numNodes), -1);
  for (std::size_t i = 0; i < ownedNodes.size(); ++i)
    ownedRow[ownedNodes[i]] = static_cast<int>(i);
  const auto& loads = conditions.loads;
  for (std::size_t k = 0; k < loads.size(); ++k)
    for (int node : loads[k].nodes)
      if (ownedRow[node] >= 0)
        for (int dof = 0; dof < 3; ++dof)
          loadTerms_.push_back(
              {3 * ownedRow[node] + dof, static_cast<int>(k), loads[k].totalForce[dof], 0});
  for (const LoadTerm& term : loadTerms_)
    loadedRows_.push_back(term.row);
  std::sort(loadedRows_.begin(), loadedRows_.end());
  loadedRows_.erase(std::unique(loadedRows_.begin(), loadedRows_.end()), loadedRows_.end());
  for (LoadTerm& term : loadTerms_)
    term.slot = loadedSlot(term.row);
  std::vector<PrescribedTerm> rowTerm(3 * ownedNodes.size(), PrescribedTerm{-1, 0.0});
  const auto& dirichlet = conditions.dirichlet;
  for (std::size_t k = 0; k < dirichlet.size(); ++k)
    for (int node : dirichlet[k].nodes)
      if (ownedRow[node] >= 0)
        for (int dof = 0; dof < 3; ++dof)
          if (dirichlet[k].dofs[dof])
            rowTerm[3 * ownedRow[node] + dof] = {static_cast<int>(k), dirichlet[k].displacement};
  constrainedRows_ = ownedConstrainedRows(constrainedDofs(conditions, numNodes), ownedNodes);
  for (int row : constrainedRows_)
    prescribedTerms_.push_back(rowTerm[static_cast<std::size_t>(row)]);
}

std::vector<double> OwnedConditions::loadShares(double t) const {
  const auto& loads = conditions_.loads;
  std::vector<double> share(loads.size());
  for (std::size_t k = 0; k < loads.size(); ++k) // each node's share, as the load defines it
    share[k] = loads[k].function(t) / static_cast<double>(loads[k].nodes.size());
  return share;
}

void OwnedConditions::addExternalForces(double t, double* forces) const {
  const std::vector<double> share = loadShares(t);
  for (const LoadTerm& term : loadTerms_)
    forces[term.row] += share[term.load] * term.factor;
}

int OwnedConditions::loadedSlot(int row) const {
  const auto it = std::lower_bound(loadedRows_.begin(), loadedRows_.end(), row);
  return it != loadedRows_.end() && *it == row ? static_cast<int>(it - loadedRows_.begin()) : -1;
}

void OwnedConditions::loadedRowForces(double t, std::vector<double>& forces) const {
  const std::vector<double> share = loadShares(t);
  forces.assign(loadedRows_.size(), 0.0);
  for (const LoadTerm& term : loadTerms_)
    forces[term.slot] += share[term.load] * term.factor;
}

void OwnedConditions::prescribedValues(double t, std::vector<double>& values) const {
  const auto& dirichlet = conditions_.dirichlet;
  std::vector<double> scale(dirichlet.size());
  for (std::size_t k = 0; k < dirichlet.size(); ++k)
    scale[k] = dirichlet[k].function(t);
  values.resize(prescribedTerms_.size());
  for (std::size_t i = 0; i < prescribedTerms_.size(); ++i)
    values[i] = prescribedTerms_[i].amplitude * scale[prescribedTerms_[i].condition];
}

void OwnedConditions::setPrescribedValues(double t, double* rows) const {
  std::vector<double> values;
  prescribedValues(t, values);
  for (std::size_t i = 0; i < values.size(); ++i)
    rows[constrainedRows_[i]] = values[i];
}

} // namespace fracsim
