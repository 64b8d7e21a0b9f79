#pragma once
// Where the vertices of a cell go when it moves: the cells are rigid, so a vertex V of a cell
// with nucleus X, displacement (u, v) and rotation psi goes to X + u + R(psi) (V - X). Contact,
// the fields and the crack pictures all place vertices through these functions, so that they
// agree to the last bit on where a cell is.

#include "fracsim/geometry/lattice.hpp"

#include <Kokkos_Macros.hpp>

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

} // namespace fracsim
