// The only translation unit that sees CGAL: Delaunay neighbours of the nuclei, then each cell
// as the domain rectangle clipped by the bisector half-planes of its Delaunay neighbours.

#include "fracsim/geometry/tessellation.hpp"

#include "fracsim/base/compressed_rows.hpp"
#include "fracsim/geometry/material_region.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace fracsim {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using DataStructure =
    CGAL::Triangulation_data_structure_2<VertexBase, CGAL::Triangulation_face_base_2<Kernel>>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;

/// Keeps the part of `poly` where (p - mid).normal <= tolerance, labelling the new edge `cutter`.
LabelledPolygon clip(const LabelledPolygon& poly, const Point2& mid, const Point2& normal,
                     double tolerance, int cutter) {
  LabelledPolygon out;
  const std::size_t n = poly.vertex.size();
  out.vertex.reserve(n + 1);
  out.label.reserve(n + 1);
  auto side = [&](const Point2& p) { return (p.x - mid.x) * normal.x + (p.y - mid.y) * normal.y; };
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& a = poly.vertex[k];
    const Point2& b = poly.vertex[(k + 1) % n];
    const double sa = side(a), sb = side(b);
    const bool aIn = sa <= tolerance, bIn = sb <= tolerance;
    if (aIn) {
      out.vertex.push_back(a);
      out.label.push_back(poly.label[k]);
    }
    if (aIn != bIn) {
      const double t = sa / (sa - sb);
      const Point2 crossing{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      out.vertex.push_back(crossing);
      // Leaving: the new edge runs along the cut. Entering: the rest of the old edge.
      out.label.push_back(aIn ? cutter : poly.label[k]);
    }
  }
  return out;
}

/// Drops vertices closer than `tolerance` to their successor (the zero-length edges that
/// degenerate configurations, such as four cocircular nuclei, leave behind).
void dropTinyEdges(LabelledPolygon& poly, double tolerance) {
  for (std::size_t k = 0; k < poly.vertex.size() && poly.vertex.size() > 3;) {
    const Point2& a = poly.vertex[k];
    const Point2& b = poly.vertex[(k + 1) % poly.vertex.size()];
    if (std::hypot(b.x - a.x, b.y - a.y) < tolerance) {
      poly.vertex.erase(poly.vertex.begin() + static_cast<long>(k));
      poly.label.erase(poly.label.begin() + static_cast<long>(k));
    } else {
      ++k;
    }
  }
}

} // namespace

namespace {

/// Per node, its Delaunay neighbours in ascending id order, as compressed rows. The
/// triangulation is gone when this returns: it is the largest thing lattice generation holds.
CompressedRows delaunayNeighbours(const std::vector<Point2>& nuclei) {
  const int n = static_cast<int>(nuclei.size());
  Delaunay delaunay;
  {
    std::vector<std::pair<Kernel::Point_2, int>> points;
    points.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      points.emplace_back(Kernel::Point_2(nuclei[i].x, nuclei[i].y), i);
    delaunay.insert(points.begin(), points.end());
  }
  if (static_cast<int>(delaunay.number_of_vertices()) != n)
    throw std::invalid_argument("two nuclei coincide");
  CompressedRows neighbours = compressedRows(n, [&](const auto& add) {
    for (auto edge = delaunay.finite_edges_begin(); edge != delaunay.finite_edges_end(); ++edge) {
      const int a = edge->first->vertex(Delaunay::cw(edge->second))->info();
      const int b = edge->first->vertex(Delaunay::ccw(edge->second))->info();
      add(a, b);
      add(b, a);
    }
  });
  // CGAL's insertion order is randomised; clipping in id order makes the cells bitwise
  // reproducible from the nuclei alone.
  for (int i = 0; i < n; ++i)
    std::sort(neighbours.value.begin() + neighbours.start[i],
              neighbours.value.begin() + neighbours.start[i + 1]);
  return neighbours;
}

/// Cell i of the Voronoi diagram clipped to `domain`: the box cut by the bisector with each
/// Delaunay neighbour, in id order.
LabelledPolygon convexCell(int i, const std::vector<Point2>& nuclei,
                           const CompressedRows& neighbours, const Box& domain,
                           double lengthTolerance) {
  LabelledPolygon cell;
  cell.vertex = {{domain.xmin, domain.ymin},
                 {domain.xmax, domain.ymin},
                 {domain.xmax, domain.ymax},
                 {domain.xmin, domain.ymax}};
  cell.label.assign(4, kBoundaryEdge);
  for (int e = neighbours.start[i]; e < neighbours.start[i + 1]; ++e) {
    const int j = neighbours.value[e];
    const Point2 mid{0.5 * (nuclei[i].x + nuclei[j].x), 0.5 * (nuclei[i].y + nuclei[j].y)};
    const Point2 normal{nuclei[j].x - nuclei[i].x, nuclei[j].y - nuclei[i].y};
    const double planeTolerance = lengthTolerance * std::hypot(normal.x, normal.y);
    cell = clip(cell, mid, normal, planeTolerance, j);
  }
  dropTinyEdges(cell, lengthTolerance);
  return cell;
}

} // namespace

Lattice clippedVoronoi(std::vector<Point2> nuclei, const Box& domain) {
  const int n = static_cast<int>(nuclei.size());
  if (n == 0)
    throw std::invalid_argument("no nuclei to tessellate");
  for (int i = 0; i < n; ++i)
    if (!domain.contains(nuclei[i]))
      throw std::invalid_argument("nucleus " + std::to_string(i) + " lies outside the domain");
  const CompressedRows neighbours = delaunayNeighbours(nuclei);

  // Tolerances relative to the domain size: far below any physical facet, far above round-off.
  const double scale = std::max(domain.xmax - domain.xmin, domain.ymax - domain.ymin);
  const double lengthTolerance = 1e-10 * scale;

  Lattice lattice;
  lattice.cellArea.resize(n);
  lattice.polarMoment.resize(n);
  lattice.polygonOffset.reserve(static_cast<std::size_t>(n) + 1);
  lattice.polygonOffset.assign(1, 0);
  // A Voronoi cell has 6 edges on average (Euler), so the arrays that grow by cell edge rarely
  // outgrow this guess and never double at the end.
  const std::size_t edges = 6 * static_cast<std::size_t>(n) + 64;
  lattice.polygonVertex.reserve(edges);
  // Cell i's facets (neighbour, length of the edges of cell i cut by that neighbour) are
  // facet[facetStart[i] .. facetStart[i+1]).
  std::vector<std::pair<int, double>> facet;
  facet.reserve(edges);
  std::vector<int> facetStart(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) {
    const LabelledPolygon cell = convexCell(i, nuclei, neighbours, domain, lengthTolerance);
    const int count = static_cast<int>(cell.vertex.size());
    for (int k = 0; k < count; ++k) {
      if (cell.label[k] == kBoundaryEdge)
        continue;
      const Point2& a = cell.vertex[k];
      const Point2& b = cell.vertex[(k + 1) % count];
      const double length = std::hypot(b.x - a.x, b.y - a.y);
      auto it = std::find_if(facet.begin() + facetStart[i], facet.end(),
                             [&](const auto& entry) { return entry.first == cell.label[k]; });
      if (it == facet.end())
        facet.emplace_back(cell.label[k], length);
      else
        it->second += length;
    }
    facetStart[i + 1] = static_cast<int>(facet.size());
    lattice.cellArea[i] = polygonArea(cell.vertex.data(), count);
    lattice.polarMoment[i] = polygonPolarMoment(cell.vertex.data(), count, nuclei[i]);
    lattice.polygonVertex.insert(lattice.polygonVertex.end(), cell.vertex.begin(),
                                 cell.vertex.end());
    lattice.polygonOffset.push_back(static_cast<std::int64_t>(lattice.polygonVertex.size()));
  }

  // A link where both cells see the facet; its length is the mean of the two (they agree to
  // round-off, which the tests check).
  for (int i = 0; i < n; ++i)
    std::sort(facet.begin() + facetStart[i], facet.begin() + facetStart[i + 1]);
  const std::size_t links = facet.size() / 2 + 64; // each facet seen from both sides
  lattice.linkNode1.reserve(links);
  lattice.linkNode2.reserve(links);
  lattice.facetLength.reserve(links);
  for (int i = 0; i < n; ++i) {
    for (int e = facetStart[i]; e < facetStart[i + 1]; ++e) {
      const auto [j, length] = facet[e];
      if (j < i)
        continue;
      const auto begin = facet.begin() + facetStart[j], end = facet.begin() + facetStart[j + 1];
      auto it = std::lower_bound(begin, end, std::make_pair(i, -1.0));
      if (it == end || it->first != i)
        continue;
      lattice.linkNode1.push_back(i);
      lattice.linkNode2.push_back(j);
      lattice.facetLength.push_back(0.5 * (length + it->second));
    }
  }
  lattice.nucleus = std::move(nuclei);
  releaseSpareCapacity(lattice);
  return lattice;
}

Lattice clippedVoronoi(std::vector<Point2> nuclei, const MaterialRegion& material) {
  const int n = static_cast<int>(nuclei.size());
  if (n == 0)
    throw std::invalid_argument("no nuclei to tessellate");
  const Box bounds = material.bounds();
  for (int i = 0; i < n; ++i)
    if (!material.containsInterior(nuclei[i], 0.0))
      throw std::invalid_argument("nucleus " + std::to_string(i) + " lies outside the material");
  const CompressedRows neighbours = delaunayNeighbours(nuclei);
  const double scale = std::max(bounds.xmax - bounds.xmin, bounds.ymax - bounds.ymin);
  std::vector<LabelledPolygon> cells(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    cells[static_cast<std::size_t>(i)] = convexCell(i, nuclei, neighbours, bounds, 1e-10 * scale);
  return clipCellsToMaterial(std::move(nuclei), cells, material);
}

} // namespace fracsim
