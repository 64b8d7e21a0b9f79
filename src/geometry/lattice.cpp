#include "fracsim/geometry/lattice.hpp"
#include "fracsim/geometry/link_section.hpp"

#include <cmath>

namespace fracsim {

double Lattice::linkArea(int k) const {
  return sectionArea(facetLength[k], thickness);
}

double Lattice::linkSecondMoment(int k) const {
  return sectionSecondMoment(facetLength[k], thickness);
}

double polygonArea(const Point2* v, int n) {
  double twiceArea = 0.0;
  for (int k = 0; k < n; ++k) {
    const Point2& a = v[k];
    const Point2& b = v[(k + 1) % n];
    twiceArea += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twiceArea;
}

double polygonPolarMoment(const Point2* v, int n, const Point2& origin) {
  // Green's theorem on the triangles (origin, a, b): exact for any simple polygon.
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double ax = v[k].x - origin.x, ay = v[k].y - origin.y;
    const double bx = v[(k + 1) % n].x - origin.x, by = v[(k + 1) % n].y - origin.y;
    const double cross = ax * by - bx * ay;
    sum += cross * (ax * ax + ax * bx + bx * bx + ay * ay + ay * by + by * by);
  }
  return sum / 12.0;
}

Point2 polygonCentroid(const Point2* v, int n) {
  double twiceArea = 0.0, cx = 0.0, cy = 0.0;
  for (int k = 0; k < n; ++k) {
    const Point2& a = v[k];
    const Point2& b = v[(k + 1) % n];
    const double cross = a.x * b.y - b.x * a.y;
    twiceArea += cross;
    cx += (a.x + b.x) * cross;
    cy += (a.y + b.y) * cross;
  }
  return {cx / (3.0 * twiceArea), cy / (3.0 * twiceArea)};
}

void completeLattice(Lattice& lattice, double thickness, double density, bool keepMasses) {
  lattice.thickness = thickness;
  if (keepMasses)
    return;
  const int numNodes = lattice.numNodes();
  lattice.mass.resize(numNodes);
  lattice.rotaryInertia.resize(numNodes);
  for (int c = 0; c < numNodes; ++c) {
    lattice.mass[c] = density * thickness * lattice.cellArea[c];
    lattice.rotaryInertia[c] = density * thickness * lattice.polarMoment[c];
  }
}

} // namespace fracsim
