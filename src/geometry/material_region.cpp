// Queries on the material of a specimen: its bounds, area, and which points and segments lie in
// it. The region itself is built in material_polygon.cpp.

#include "fracsim/geometry/material_region.hpp"

#include "fracsim/base/errors.hpp"

#include <algorithm>
#include <cmath>

namespace fracsim {

namespace {

double cross(double ax, double ay, double bx, double by) {
  return ax * by - ay * bx;
}

/// Distance from p to the segment a-b [m].
double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  const double s =
      length2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + s * dx), p.y - (a.y + s * dy));
}

} // namespace

Box MaterialRegion::bounds() const {
  Box box{1e300, 1e300, -1e300, -1e300};
  for (const Point2& p : rings.front())
    box = {std::min(box.xmin, p.x), std::min(box.ymin, p.y), std::max(box.xmax, p.x),
           std::max(box.ymax, p.y)};
  return box;
}

double MaterialRegion::area() const {
  double total = 0.0;
  for (const auto& ring : rings)
    total += polygonArea(ring.data(), static_cast<int>(ring.size()));
  return total;
}

bool MaterialRegion::containsInterior(const Point2& p, double margin) const {
  // Crossing number over every ring: the holes' rings count like the outer one.
  bool inside = false;
  for (const auto& ring : rings) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point2& a = ring[k];
      const Point2& b = ring[(k + 1) % n];
      if (margin > 0.0 && distanceToSegment(p, a, b) <= margin)
        return false;
      if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
        inside = !inside;
    }
  }
  return inside;
}

bool MaterialRegion::segmentTouchesBoundary(const Point2& a, const Point2& b,
                                            double tolerance) const {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  for (const auto& ring : rings) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point2& p = ring[k];
      const Point2& q = ring[(k + 1) % n];
      const double ex = q.x - p.x, ey = q.y - p.y;
      const double edge = std::hypot(ex, ey);
      const double sideP = cross(dx, dy, p.x - a.x, p.y - a.y) / length;
      const double sideQ = cross(dx, dy, q.x - a.x, q.y - a.y) / length;
      const double sideA = cross(ex, ey, a.x - p.x, a.y - p.y) / edge;
      const double sideB = cross(ex, ey, b.x - p.x, b.y - p.y) / edge;
      const bool apart =
          (sideP < -tolerance && sideQ > tolerance) || (sideP > tolerance && sideQ < -tolerance);
      const bool across =
          (sideA < -tolerance && sideB > tolerance) || (sideA > tolerance && sideB < -tolerance);
      if ((apart && across) || distanceToSegment(p, a, b) <= tolerance ||
          distanceToSegment(q, a, b) <= tolerance || distanceToSegment(a, p, q) <= tolerance ||
          distanceToSegment(b, p, q) <= tolerance)
        return true;
    }
  }
  return false;
}

NamedPolygon polygonParameter(const std::vector<double>& coordinates, const std::string& path) {
  if (coordinates.size() % 2 != 0)
    throw InputError(path + ": needs x and y for each vertex, got " +
                     std::to_string(coordinates.size()) + " numbers");
  if (coordinates.size() < 6)
    throw InputError(path + ": a polygon needs 3 vertices at least, got " +
                     std::to_string(coordinates.size() / 2));
  NamedPolygon polygon{{}, path};
  for (std::size_t k = 0; k < coordinates.size(); k += 2)
    polygon.vertex.push_back({coordinates[k], coordinates[k + 1]});
  return polygon;
}

} // namespace fracsim
