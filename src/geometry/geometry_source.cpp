#include "fracsim/geometry/geometry_source.hpp"

#include "fracsim/input_error.hpp"
#include "fracsim/io/parameters.hpp"
#include "fracsim/registry.hpp"

namespace fracsim {

Teuchos::ParameterList geometryValidParameters() {
  Teuchos::ParameterList list("Geometry");
  const auto& registry = Registry<GeometrySource>::instance();
  declareChoice(list, "Type", "Voronoi", registry.names(),
                "Where the lattice comes from; the sublist of the same name configures it");
  declareDouble(list, "Thickness", 0.1, "Out-of-plane thickness t of the plane model [m]",
                positive());
  for (const auto& name : registry.names())
    list.set(name, registry.create(name)->validParameters());
  return list;
}

Lattice buildLattice(const Teuchos::ParameterList& geometry, const std::string& path,
                     double density, const std::string& deckDirectory) {
  const auto& type = geometry.get<std::string>("Type");
  const auto source = Registry<GeometrySource>::instance().create(type);
  if (!source)
    throw InputError(path + "/Type: unknown geometry \"" + type + "\"");
  Lattice lattice = source->build(geometry.sublist(type), path + "/" + type, deckDirectory);
  completeLattice(lattice, geometry.get<double>("Thickness"), density, source->givesMasses());
  return lattice;
}

} // namespace fracsim
