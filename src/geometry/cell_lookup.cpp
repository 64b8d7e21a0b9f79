#include "fracsim/geometry/cell_lookup.hpp"

#include <algorithm>

namespace fracsim {

bool polygonContains(const Point2* vertices, int count, const Point2& point) {
  // Crossing number, with the points on an edge counted in: a point on a facet belongs to both
  // cells, and the caller takes the first.
  bool inside = false;
  for (int k = 0, j = count - 1; k < count; j = k++) {
    const Point2 &a = vertices[j], &b = vertices[k];
    const double cross = (b.x - a.x) * (point.y - a.y) - (b.y - a.y) * (point.x - a.x);
    const bool withinX = point.x >= std::min(a.x, b.x) && point.x <= std::max(a.x, b.x);
    const bool withinY = point.y >= std::min(a.y, b.y) && point.y <= std::max(a.y, b.y);
    if (cross == 0.0 && withinX && withinY)
      return true;
    if ((a.y > point.y) != (b.y > point.y)) {
      // The edge crosses the horizontal line through the point: at which x?
      const double x = a.x + (point.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (point.x < x)
        inside = !inside;
    }
  }
  return inside;
}

int cellContaining(const Lattice& lattice, const Point2& point) {
  if (!lattice.hasPolygons()) {
    int nearest = -1;
    double best = 0.0;
    for (int c = 0; c < lattice.numNodes(); ++c) {
      const double dx = lattice.nucleus[c].x - point.x, dy = lattice.nucleus[c].y - point.y;
      const double distance = dx * dx + dy * dy;
      if (nearest < 0 || distance < best) {
        nearest = c;
        best = distance;
      }
    }
    return nearest;
  }
  for (int c = 0; c < lattice.numNodes(); ++c) {
    const Point2* vertices = lattice.polygonVertex.data() + lattice.polygonOffset[c];
    const int count = lattice.numCellVertices(c);
    // The bounding box first: most cells are far from the point.
    Box box{vertices[0].x, vertices[0].y, vertices[0].x, vertices[0].y};
    for (int k = 1; k < count; ++k) {
      box.xmin = std::min(box.xmin, vertices[k].x);
      box.xmax = std::max(box.xmax, vertices[k].x);
      box.ymin = std::min(box.ymin, vertices[k].y);
      box.ymax = std::max(box.ymax, vertices[k].y);
    }
    if (box.contains(point) && polygonContains(vertices, count, point))
      return c;
  }
  return -1;
}

} // namespace fracsim
