// Geometry/Type = Regular: square or triangular lattices, for verification.

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/geometry/geometry_source.hpp"
#include "fracsim/geometry/tessellation.hpp"

#include <utility>

namespace fracsim {

namespace {

/// Square or triangular lattice whose cells are the clipped Voronoi cells of its nodes.
class RegularSource : public GeometrySource {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Regular");
    declareChoice(list, "Pattern", "Square", {"Square", "Triangular"},
                  "Square: nodes at the centres of s x s squares tiling the domain; Triangular: "
                  "rows s sqrt(3)/2 apart, alternate rows shifted by s/2");
    declareDoubleArray(list, "Domain", {0.0, 0.0, 0.1, 0.1},
                       "Rectangle {xmin, ymin, xmax, ymax} the cells tile [m]", anyNumber(), 4,
                       ArrayShape::Box);
    declareDouble(list, "Spacing", 0.002,
                  "Distance s between neighbouring nodes; must divide the domain's width (and "
                  "height for Square) [m]",
                  positive());
    return list;
  }

  Lattice build(const Teuchos::ParameterList& parameters, const std::string& path,
                const std::string& /*deckDirectory*/) const override {
    const auto domain = doubleArray(parameters, "Domain");
    const Box box{domain[0], domain[1], domain[2], domain[3]};
    const double spacing = parameters.get<double>("Spacing");
    if (box.area() / (spacing * spacing) > 2.0e8)
      throw InputError(path + "/Spacing: too many cells for fracsim to build (2e8 at most)");
    const bool square = parameters.get<std::string>("Pattern") == "Square";
    std::vector<Point2> nodes;
    try {
      nodes = square ? squareLatticeNodes(box, spacing) : triangularLatticeNodes(box, spacing);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + "/Spacing: " + e.what() + " (domain " +
                       std::to_string(box.xmax - box.xmin) + " x " +
                       std::to_string(box.ymax - box.ymin) + ", spacing " +
                       std::to_string(spacing) + ")");
    }
    return clippedVoronoi(std::move(nodes), box);
  }
};

const Registrar<GeometrySource, RegularSource> registrar("Regular");

} // namespace

} // namespace fracsim
