// The material of a specimen from the deck's polygons, with CGAL's Boolean operations in exact
// arithmetic: whether a polygon is simple, whether a hole takes material, whether what is left
// is in one piece. Compiled with CGAL's flags, like the tessellation.

#include "fracsim/geometry/material_region.hpp"

#include "fracsim/base/errors.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <list>

namespace fracsim {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

/// The deck's polygon in exact arithmetic; throws InputError when it is not simple.
Polygon exactPolygon(const NamedPolygon& named) {
  Polygon polygon;
  for (const Point2& p : named.vertex)
    polygon.push_back(Kernel::Point_2(p.x, p.y));
  if (!polygon.is_simple())
    throw InputError(named.path + ": the polygon is not simple (two of its edges cross or touch, "
                                  "or two consecutive vertices coincide)");
  return polygon;
}

/// The area of a set of polygons with holes, exactly.
Kernel::FT setArea(const PolygonSet& set) {
  std::list<PolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  Kernel::FT area = 0;
  for (const auto& piece : pieces) {
    area += piece.outer_boundary().area();
    for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
      area += hole->area(); // clockwise: negative
  }
  return area;
}

/// The vertices of an exact ring, rounded to doubles.
std::vector<Point2> roundedRing(const Polygon& polygon) {
  std::vector<Point2> ring;
  for (auto v = polygon.vertices_begin(); v != polygon.vertices_end(); ++v)
    ring.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  return ring;
}

} // namespace

MaterialRegion materialRegion(const NamedPolygon& boundary,
                              const std::vector<NamedPolygon>& holes) {
  const Polygon outer = exactPolygon(boundary);
  if (outer.orientation() != CGAL::COUNTERCLOCKWISE)
    throw InputError(boundary.path + ": the polygon runs clockwise; list its vertices "
                                     "counter-clockwise");
  PolygonSet material(outer);
  for (const NamedPolygon& named : holes) {
    Polygon hole = exactPolygon(named);
    if (hole.orientation() != CGAL::COUNTERCLOCKWISE)
      hole.reverse_orientation();
    PolygonSet taken(material);
    taken.intersection(hole);
    if (setArea(taken) <= 0)
      throw InputError(named.path + ": the hole lies outside the material (it takes none of it)");
    material.difference(hole);
    const auto pieces = material.number_of_polygons_with_holes();
    if (pieces == 0)
      throw InputError(named.path + ": the hole removes all the material");
    if (pieces > 1)
      throw InputError(named.path + ": the hole splits the material into " +
                       std::to_string(pieces) + " pieces; a specimen is one piece");
  }
  std::list<PolygonWithHoles> pieces;
  material.polygons_with_holes(std::back_inserter(pieces));
  const PolygonWithHoles& piece = pieces.front();
  MaterialRegion region;
  region.rings.push_back(roundedRing(piece.outer_boundary()));
  for (auto hole = piece.holes_begin(); hole != piece.holes_end(); ++hole)
    region.rings.push_back(roundedRing(*hole));
  return region;
}

} // namespace fracsim
