#include "fracsim/loads/region.hpp"

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"

#include <algorithm>
#include <sstream>

namespace fracsim {

void declareRegionParameters(Teuchos::ParameterList& list) {
  declareDoubleArray(list, "Region", {0.0, 0.0, 0.002, 0.1},
                     kOptional + "Box {xmin, ymin, xmax, ymax}: the cells whose nucleus lies in "
                                 "it (closed) [m]; give this or Node IDs",
                     anyNumber(), 4, ArrayShape::Box);
  declareIntArray(list, "Node IDs", {0},
                  kOptional + "Ids of the selected nodes; give this or Region", nonNegative());
}

Region readRegion(const Teuchos::ParameterList& list, const std::string& path) {
  const bool hasBox = list.isParameter("Region"), hasIds = list.isParameter("Node IDs");
  if (hasBox == hasIds)
    throw InputError(path + (hasBox ? ": give either \"Region\" or \"Node IDs\", not both"
                                    : ": missing \"Region\" (a box) or \"Node IDs\""));
  Region region;
  region.byBox = hasBox;
  if (hasBox) {
    const auto box = doubleArray(list, "Region");
    region.box = {box[0], box[1], box[2], box[3]};
  } else {
    region.nodeIds = intArray(list, "Node IDs");
  }
  return region;
}

std::vector<int> selectNodes(const Region& region, const Lattice& lattice,
                             const std::string& path) {
  std::vector<int> nodes;
  if (region.byBox) {
    for (int c = 0; c < lattice.numNodes(); ++c)
      if (region.box.contains(lattice.nucleus[c]))
        nodes.push_back(c);
    if (nodes.empty()) {
      std::ostringstream message;
      message << path << "/Region: the box {" << region.box.xmin << ", " << region.box.ymin << ", "
              << region.box.xmax << ", " << region.box.ymax << "} contains no cell nucleus";
      throw InputError(message.str());
    }
    return nodes;
  }
  for (int id : region.nodeIds)
    if (id < 0 || id >= lattice.numNodes())
      throw InputError(path + "/Node IDs: node " + std::to_string(id) +
                       " does not exist (ids run 0.." + std::to_string(lattice.numNodes() - 1) +
                       ")");
  nodes = region.nodeIds;
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  if (nodes.empty())
    throw InputError(path + "/Node IDs: selects no node");
  return nodes;
}

} // namespace fracsim
