#pragma once
// The material of a specimen of any shape (docs/model.md, "Specimens of any shape"): a simple
// polygon minus holes, and the clipping of Voronoi cells to it. Plain data; the polygon Boolean
// operations that build the region (exact CGAL arithmetic) stay in material_polygon.cpp.

#include "fracsim/geometry/lattice.hpp"

#include <string>
#include <vector>

namespace fracsim {

/// The material a lattice fills, as closed rings with the material on the left of every edge:
/// the outer ring counter-clockwise (a notch that reaches the boundary is part of it), then one
/// clockwise ring per hole inside.
struct MaterialRegion {
  std::vector<std::vector<Point2>> rings;

  /// The smallest box around the outer ring [m].
  Box bounds() const;
  /// The material's area [m^2].
  double area() const;
  /// Whether p lies in the material farther than `margin` from its boundary [m].
  bool containsInterior(const Point2& p, double margin) const;
  /// Whether the segment a-b touches the material's boundary (a link that would bridge a hole,
  /// a notch or a re-entrant corner), within `tolerance` [m].
  bool segmentTouchesBoundary(const Point2& a, const Point2& b, double tolerance) const;
};

/// A polygon of the deck and the parameter that gave it, for messages.
struct NamedPolygon {
  std::vector<Point2> vertex;
  std::string path;
};

/// The polygon of a flat array {x0, y0, x1, y1, ...}; throws InputError naming `path` when the
/// count is odd or below three vertices.
NamedPolygon polygonParameter(const std::vector<double>& coordinates, const std::string& path);

/// The material of `boundary` (simple, counter-clockwise) minus `holes` (simple, either
/// orientation). Throws InputError naming the polygon at fault: one that is not simple, a
/// clockwise boundary, a hole that takes no material, a hole that splits the material into
/// pieces or removes all of it.
MaterialRegion materialRegion(const NamedPolygon& boundary, const std::vector<NamedPolygon>& holes);

/// A convex polygon whose edge k runs from vertex k to vertex k+1 and lies on the bisector with
/// neighbour label[k] (a node id) or, with kBoundaryEdge, on the boundary.
struct LabelledPolygon {
  std::vector<Point2> vertex;
  std::vector<int> label;
};

/// Label of a polygon edge on the boundary of the domain or the material, not between cells.
constexpr int kBoundaryEdge = -1;

/// Cells of the Voronoi diagram of `nuclei` (all in the material) clipped to `material`, from
/// the convex cells clipped to its bounds (`convexCells`, edges labelled by neighbour): each
/// cell is the piece of its Voronoi cell around its nucleus, plus the pieces a hole or a notch
/// cuts off from their nucleus, which go to the neighbour across their longest facet; two
/// cells are linked when they share a facet in the material and the segment between their
/// nuclei stays in the material. Fills what clippedVoronoi() fills.
Lattice clipCellsToMaterial(std::vector<Point2> nuclei,
                            const std::vector<LabelledPolygon>& convexCells,
                            const MaterialRegion& material);

} // namespace fracsim
