#pragma once
// Where the vertices of a cell go when it moves: the cells are rigid, so a vertex V of a cell
// with nucleus X, displacement (u, v) and rotation psi goes to X + u + R(psi) (V - X). Contact,
// the fields and the crack pictures all place vertices through these functions, so that they
// agree to the last bit on where a cell is.

#include "fracsim/geometry/lattice.hpp"

#include <Kokkos_Macros.hpp>

#include <cmath>

namespace fracsim {

namespace detail {

/// base + [a -b; b a] (rx, ry): the one expression shape of both functions below, with
/// (a, b) = (cos psi, sin psi) for a place and (cos psi - 1, sin psi) for a displacement.
KOKKOS_INLINE_FUNCTION Point2 turnedArm(double baseX, double baseY, double rx, double ry, double a,
                                        double b) {
  return {baseX + a * rx - b * ry, baseY + b * rx + a * ry};
}

} // namespace detail

/// The current place [m] of the reference vertex `vertex` of a cell with reference nucleus
/// `nucleus`, displacement (u, v) [m] and rotation psi, given as cosine = cos psi and sine =
/// sin psi (once per cell: a cell has several vertices).
KOKKOS_INLINE_FUNCTION Point2 placedVertex(const Point2& nucleus, const Point2& vertex, double u,
                                           double v, double cosine, double sine) {
  return detail::turnedArm(nucleus.x + u, nucleus.y + v, vertex.x - nucleus.x, vertex.y - nucleus.y,
                           cosine, sine);
}

/// The displacement u + (R(psi) - I) (V - X) [m] of that vertex: written as such rather than as
/// placedVertex() - vertex, which would lose the digits of a small displacement to the size of
/// the coordinates.
KOKKOS_INLINE_FUNCTION Point2 vertexDisplacement(const Point2& nucleus, const Point2& vertex,
                                                 double u, double v, double cosine, double sine) {
  return detail::turnedArm(u, v, vertex.x - nucleus.x, vertex.y - nucleus.y, cosine - 1.0, sine);
}

/// How far the two faces of a facet have moved apart: `opening` along the facet's normal (the
/// link axis turned by the mean rotation of its two cells), `sliding` along the facet [m].
struct FacetSeparation {
  double opening = 0.0; ///< positive when the faces part, negative when they overlap
  double sliding = 0.0; ///< positive when cell 2's face moves counter-clockwise past cell 1's
};

/// The separation at the facet of the link from nucleus X1 to nucleus X2, measured at the
/// link's midpoint (which lies on the facet of a Voronoi cell), each face carried rigidly by its
/// cell with displacement (u_i, v_i) and rotation psi_i. Crack openings in sensors and fields.
KOKKOS_INLINE_FUNCTION FacetSeparation facetSeparation(const Point2& x1, const Point2& x2,
                                                       double u1, double v1, double psi1, double u2,
                                                       double v2, double psi2) {
  const Point2 middle{0.5 * (x1.x + x2.x), 0.5 * (x1.y + x2.y)};
  const Point2 d1 = vertexDisplacement(x1, middle, u1, v1, std::cos(psi1), std::sin(psi1));
  const Point2 d2 = vertexDisplacement(x2, middle, u2, v2, std::cos(psi2), std::sin(psi2));
  const double gapX = d2.x - d1.x, gapY = d2.y - d1.y;
  const double axis = std::atan2(x2.y - x1.y, x2.x - x1.x) + 0.5 * (psi1 + psi2);
  const double nx = std::cos(axis), ny = std::sin(axis);
  return {gapX * nx + gapY * ny, -gapX * ny + gapY * nx};
}

} // namespace fracsim
