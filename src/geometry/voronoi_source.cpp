// Geometry/Type = Voronoi: random nuclei at a minimum distance, clipped Voronoi cells.

#include "fracsim/base/errors.hpp"
#include "fracsim/base/parameters.hpp"
#include "fracsim/base/registry.hpp"
#include "fracsim/geometry/geometry_source.hpp"
#include "fracsim/geometry/tessellation.hpp"

#include <utility>

namespace fracsim {

namespace {

/// Random Voronoi lattice of a rectangle (docs/model.md, "Lattice").
class VoronoiSource : public GeometrySource {
public:
  Teuchos::ParameterList validParameters() const override {
    Teuchos::ParameterList list("Voronoi");
    declareDoubleArray(list, "Domain", {0.0, 0.0, 0.1, 0.1},
                       "Rectangle {xmin, ymin, xmax, ymax} the cells tile [m]", anyNumber(), 4,
                       ArrayShape::Box);
    declareDouble(list, "Cell Size", 0.002,
                  "Mean nucleus spacing s: the domain holds round(area / s^2) cells [m]",
                  positive());
    declareDouble(list, "Minimum Distance Factor", 0.5,
                  "No two nuclei closer than this times Cell Size (random sequential addition)",
                  {0.0, 0.75, true, false});
    declareInt(list, "Seed", 1, "Seed of the nuclei's random generator (mt19937_64)",
               nonNegative());
    declareInt(list, "Lloyd Iterations", 0,
               "Moves of the nuclei to their cell centroids, for more regular cells",
               closed(0, 1000));
    return list;
  }

  Lattice build(const Teuchos::ParameterList& parameters, const std::string& path,
                const std::string& /*deckDirectory*/) const override {
    const auto domain = doubleArray(parameters, "Domain");
    const Box box{domain[0], domain[1], domain[2], domain[3]};
    const double cellSize = parameters.get<double>("Cell Size");
    const double minDistance = parameters.get<double>("Minimum Distance Factor") * cellSize;
    const double cells = box.area() / (cellSize * cellSize);
    if (cells > 2.0e8)
      throw InputError(path + "/Cell Size: " + std::to_string(cells) +
                       " cells is more than fracsim can build (2e8)");
    std::vector<Point2> nuclei;
    try {
      nuclei = randomNuclei(box, cellSize, minDistance,
                            static_cast<std::uint64_t>(parameters.get<int>("Seed")));
    } catch (const std::exception& e) {
      throw InputError(path + "/Minimum Distance Factor: " + e.what());
    }
    nuclei = lloydRelaxation(std::move(nuclei), box, parameters.get<int>("Lloyd Iterations"));
    return clippedVoronoi(std::move(nuclei), box);
  }
};

const Registrar<GeometrySource, VoronoiSource> registrar("Voronoi");

} // namespace

} // namespace fracsim
