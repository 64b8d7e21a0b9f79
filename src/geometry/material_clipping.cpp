// The cells of a specimen of any shape: convex Voronoi cells clipped to the material, the
// pieces a hole or a notch cuts off their nucleus handed to a neighbour, and the facets and
// links of the result. No CGAL: the clipping is of a convex polygon by straight edges.

#include "fracsim/geometry/material_region.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace fracsim {

namespace {

double cross(const Point2& a, const Point2& b) {
  return a.x * b.y - a.y * b.x;
}
double dot(const Point2& a, const Point2& b) {
  return a.x * b.x + a.y * b.y;
}
Point2 minus(const Point2& a, const Point2& b) {
  return {a.x - b.x, a.y - b.y};
}
Point2 along(const Point2& a, const Point2& d, double s) {
  return {a.x + s * d.x, a.y + s * d.y};
}

/// A straight edge of the material's boundary, material on its left.
struct Edge {
  Point2 a, b;
};

/// Distance from p to the segment a-b [m].
double distanceToSegment(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 d = minus(b, a);
  const double length2 = dot(d, d);
  const double s = length2 > 0.0 ? std::clamp(dot(minus(p, a), d) / length2, 0.0, 1.0) : 0.0;
  const Point2 q = along(a, d, s);
  return std::hypot(p.x - q.x, p.y - q.y);
}

/// Winding number of the closed ring about p (non-zero: inside).
int windingNumber(const std::vector<Point2>& ring, const Point2& p) {
  int winding = 0;
  const std::size_t n = ring.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point2& a = ring[k];
    const Point2& b = ring[(k + 1) % n];
    const double side = cross(minus(b, a), minus(p, a));
    if (a.y <= p.y) {
      if (b.y > p.y && side > 0.0)
        ++winding;
    } else if (b.y <= p.y && side < 0.0) {
      --winding;
    }
  }
  return winding;
}

/// The material's edges in the bins of a uniform grid, to find those near a cell.
class EdgeGrid {
public:
  EdgeGrid(const MaterialRegion& material, double pitch) : bounds_(material.bounds()) {
    for (const auto& ring : material.rings)
      for (std::size_t k = 0; k < ring.size(); ++k)
        edges_.push_back({ring[k], ring[(k + 1) % ring.size()]});
    const double width = bounds_.xmax - bounds_.xmin, height = bounds_.ymax - bounds_.ymin;
    pitch_ = std::max(pitch, 1e-3 * std::max(width, height));
    nx_ = std::max(1L, static_cast<long>(std::ceil(width / pitch_)));
    ny_ = std::max(1L, static_cast<long>(std::ceil(height / pitch_)));
    std::vector<std::pair<long, int>> entries;
    for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
      const Edge& edge = edges_[static_cast<std::size_t>(e)];
      const Box box{std::min(edge.a.x, edge.b.x), std::min(edge.a.y, edge.b.y),
                    std::max(edge.a.x, edge.b.x), std::max(edge.a.y, edge.b.y)};
      forBins(box, [&](long bin) { entries.emplace_back(bin, e); });
    }
    std::sort(entries.begin(), entries.end());
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    for (const auto& entry : entries)
      ++start_[static_cast<std::size_t>(entry.first) + 1];
    for (std::size_t b = 1; b < start_.size(); ++b)
      start_[b] += start_[b - 1];
    binEdge_.reserve(entries.size());
    for (const auto& entry : entries)
      binEdge_.push_back(entry.second);
  }

  /// The edges whose bins meet `box`, each once, in ascending order.
  void near(const Box& box, std::vector<int>& out) const {
    out.clear();
    forBins(box, [&](long bin) {
      for (int k = start_[static_cast<std::size_t>(bin)];
           k < start_[static_cast<std::size_t>(bin) + 1]; ++k)
        out.push_back(binEdge_[static_cast<std::size_t>(k)]);
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

  /// Edge e of the material.
  const Edge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  /// Every edge of the material.
  const std::vector<Edge>& edges() const { return edges_; }

private:
  template <class Visit> void forBins(const Box& box, Visit&& visit) const {
    auto binX = [&](double x) {
      return std::clamp(static_cast<long>(std::floor((x - bounds_.xmin) / pitch_)), 0L, nx_ - 1);
    };
    auto binY = [&](double y) {
      return std::clamp(static_cast<long>(std::floor((y - bounds_.ymin) / pitch_)), 0L, ny_ - 1);
    };
    for (long j = binY(box.ymin); j <= binY(box.ymax); ++j)
      for (long i = binX(box.xmin); i <= binX(box.xmax); ++i)
        visit(j * nx_ + i);
  }

  Box bounds_;
  double pitch_ = 1.0;
  long nx_ = 1, ny_ = 1;
  std::vector<Edge> edges_;
  std::vector<int> start_;
  std::vector<int> binEdge_;
};

/// A directed piece of a clipped cell's boundary, the cell on its left.
struct Segment {
  Point2 a, b;
  int label;
};

/// Adds to `params` where the segment a-b (direction d) meets the segments `others`: their
/// endpoints on it and their crossings, as fractions in (0, 1) of its length.
template <class Others>
void splitPoints(const Point2& a, const Point2& d, const Others& others, double tolerance,
                 std::vector<double>& params) {
  const double length = std::hypot(d.x, d.y);
  const double length2 = length * length;
  for (const auto& [p, q] : others) {
    const double sideP = cross(d, minus(p, a)) / length, sideQ = cross(d, minus(q, a)) / length;
    const bool pOn = std::abs(sideP) <= tolerance, qOn = std::abs(sideQ) <= tolerance;
    if (pOn)
      params.push_back(dot(minus(p, a), d) / length2);
    if (qOn)
      params.push_back(dot(minus(q, a), d) / length2);
    if (!pOn && !qOn && (sideP < 0.0) != (sideQ < 0.0)) {
      const double t = sideP / (sideP - sideQ); // along p-q
      params.push_back(dot(minus(along(p, minus(q, p), t), a), d) / length2);
    }
  }
  params.erase(
      std::remove_if(params.begin(), params.end(), [](double s) { return !(s > 0.0 && s < 1.0); }),
      params.end());
  params.push_back(0.0);
  params.push_back(1.0);
  std::sort(params.begin(), params.end());
}

/// One connected piece of a cell clipped to the material: its outer ring, then its holes.
struct Piece {
  std::vector<LabelledPolygon> rings;
};

/// Signed area of a ring [m^2].
double ringArea(const LabelledPolygon& ring) {
  return polygonArea(ring.vertex.data(), static_cast<int>(ring.vertex.size()));
}

/// Closes the directed segments into rings: each segment is followed by the one that starts
/// where it ends (the leftmost turn where several do, which keeps pieces that touch at a point
/// apart), and consecutive collinear segments of one label merge.
std::vector<LabelledPolygon> closeRings(const std::vector<Segment>& segments, double tolerance) {
  const std::size_t n = segments.size();
  std::vector<std::size_t> next(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 d = minus(segments[i].b, segments[i].a);
    double bestGap = 1e300, bestTurn = -1e300;
    for (std::size_t j = 0; j < n; ++j) {
      const double gap =
          std::hypot(segments[j].a.x - segments[i].b.x, segments[j].a.y - segments[i].b.y);
      const Point2 e = minus(segments[j].b, segments[j].a);
      const double turn = std::atan2(cross(d, e), dot(d, e));
      const bool close = gap <= 10.0 * tolerance;
      if ((close && (bestGap > 10.0 * tolerance || turn > bestTurn)) ||
          (!close && bestGap > 10.0 * tolerance && gap < bestGap)) {
        bestGap = gap;
        bestTurn = turn;
        next[i] = j;
      }
    }
    if (!(bestGap <= 1e4 * tolerance))
      throw std::runtime_error("a cell clipped to the material does not close (a gap of " +
                               std::to_string(bestGap) + " m)");
  }
  std::vector<LabelledPolygon> rings;
  std::vector<char> used(n, 0);
  for (std::size_t start = 0; start < n; ++start) {
    if (used[start])
      continue;
    LabelledPolygon ring;
    for (std::size_t s = start; s < n && !used[s]; s = next[s]) {
      used[s] = 1;
      const Segment& segment = segments[s];
      if (!ring.vertex.empty() && ring.label.back() == segment.label) {
        const Point2 d = minus(segment.a, ring.vertex.back());
        const Point2 e = minus(segment.b, segment.a);
        if (std::abs(cross(d, e)) <= tolerance * std::hypot(e.x, e.y))
          continue; // the previous segment runs on along this one
      }
      ring.vertex.push_back(segment.a);
      ring.label.push_back(segment.label);
    }
    // The last segment may run on into the first.
    while (ring.vertex.size() > 3 && ring.label.back() == ring.label.front()) {
      const Point2 d = minus(ring.vertex.front(), ring.vertex.back());
      const Point2 e = minus(ring.vertex[1], ring.vertex.front());
      if (std::abs(cross(d, e)) > tolerance * std::hypot(e.x, e.y))
        break;
      ring.vertex.erase(ring.vertex.begin());
      ring.label.erase(ring.label.begin());
    }
    if (ring.vertex.size() >= 3 && std::abs(ringArea(ring)) > tolerance * tolerance)
      rings.push_back(std::move(ring));
  }
  return rings;
}

/// The pieces of the convex `cell` in the material, the one around `nucleus` first, given the
/// material's edges near the cell.
std::vector<Piece> clipCell(const LabelledPolygon& cell, const Point2& nucleus,
                            const std::vector<Edge>& near, const MaterialRegion& material,
                            double tolerance) {
  const std::size_t n = cell.vertex.size();
  std::vector<std::pair<Point2, Point2>> cellEdges(n), materialEdges;
  for (std::size_t k = 0; k < n; ++k)
    cellEdges[k] = {cell.vertex[k], cell.vertex[(k + 1) % n]};
  for (const Edge& e : near)
    materialEdges.emplace_back(e.a, e.b);
  std::vector<Segment> segments;
  std::vector<double> params;
  // The cell's edges where they lie in the material; on the material's boundary, once.
  for (std::size_t k = 0; k < n; ++k) {
    const Point2 a = cellEdges[k].first, d = minus(cellEdges[k].second, a);
    const double length = std::hypot(d.x, d.y);
    params.clear();
    splitPoints(a, d, materialEdges, tolerance, params);
    for (std::size_t p = 0; p + 1 < params.size(); ++p) {
      if ((params[p + 1] - params[p]) * length <= tolerance)
        continue;
      const Point2 middle = along(a, d, 0.5 * (params[p] + params[p + 1]));
      const Edge* on = nullptr;
      for (const Edge& e : near)
        if (distanceToSegment(middle, e.a, e.b) <= tolerance)
          on = &e;
      const bool inside =
          on ? dot(d, minus(on->b, on->a)) > 0.0 : material.containsInterior(middle, 0.0);
      if (inside)
        segments.push_back({along(a, d, params[p]), along(a, d, params[p + 1]),
                            on ? kBoundaryEdge : cell.label[k]});
    }
  }
  // The material's edges where they run inside the cell.
  for (const Edge& e : near) {
    const Point2 d = minus(e.b, e.a);
    const double length = std::hypot(d.x, d.y);
    params.clear();
    splitPoints(e.a, d, cellEdges, tolerance, params);
    for (std::size_t p = 0; p + 1 < params.size(); ++p) {
      if ((params[p + 1] - params[p]) * length <= tolerance)
        continue;
      const Point2 middle = along(e.a, d, 0.5 * (params[p] + params[p + 1]));
      bool inside = true;
      for (std::size_t k = 0; k < n && inside; ++k) {
        const Point2 side = minus(cellEdges[k].second, cellEdges[k].first);
        inside =
            cross(side, minus(middle, cellEdges[k].first)) > tolerance * std::hypot(side.x, side.y);
      }
      if (inside)
        segments.push_back({along(e.a, d, params[p]), along(e.a, d, params[p + 1]), kBoundaryEdge});
    }
  }
  std::vector<LabelledPolygon> rings = closeRings(segments, tolerance);
  std::vector<Piece> pieces;
  std::vector<LabelledPolygon> holes;
  for (auto& ring : rings)
    (ringArea(ring) > 0.0 ? pieces.emplace_back().rings : holes).push_back(std::move(ring));
  for (auto& hole : holes) {
    Piece* home = pieces.empty() ? nullptr : &pieces.front();
    for (Piece& piece : pieces)
      if (windingNumber(piece.rings.front().vertex, hole.vertex.front()) != 0)
        home = &piece;
    if (home)
      home->rings.push_back(std::move(hole));
  }
  for (std::size_t p = 0; p < pieces.size(); ++p)
    if (windingNumber(pieces[p].rings.front().vertex, nucleus) != 0) {
      std::swap(pieces[0], pieces[p]);
      break;
    }
  return pieces;
}

/// The rings of a cell as one closed vertex loop: each further ring joins the loop by a slit of
/// zero width from its vertex nearest to the loop, so areas, moments and pictures come out as
/// those of the rings together.
std::vector<Point2> bridgedLoop(const std::vector<const LabelledPolygon*>& rings,
                                double tolerance) {
  std::vector<Point2> loop = rings.front()->vertex;
  for (std::size_t r = 1; r < rings.size(); ++r) {
    const auto& ring = rings[r]->vertex;
    std::size_t bestLoop = 0, bestRing = 0;
    double best = 1e300;
    for (std::size_t i = 0; i < loop.size(); ++i)
      for (std::size_t j = 0; j < ring.size(); ++j) {
        const double d = std::hypot(loop[i].x - ring[j].x, loop[i].y - ring[j].y);
        if (d < best) {
          best = d;
          bestLoop = i;
          bestRing = j;
        }
      }
    std::vector<Point2> joined(loop.begin(), loop.begin() + static_cast<long>(bestLoop) + 1);
    // Rings that touch at a vertex join there without a slit (no edge of zero length).
    const bool touching = best <= tolerance;
    for (std::size_t j = touching ? 1 : 0; j < ring.size() + (touching ? 0 : 1); ++j)
      joined.push_back(ring[(bestRing + j) % ring.size()]);
    joined.insert(joined.end(), loop.begin() + static_cast<long>(bestLoop), loop.end());
    loop = std::move(joined);
  }
  return loop;
}

} // namespace

Lattice clipCellsToMaterial(std::vector<Point2> nuclei,
                            const std::vector<LabelledPolygon>& convexCells,
                            const MaterialRegion& material) {
  const int n = static_cast<int>(nuclei.size());
  const Box bounds = material.bounds();
  const double scale = std::max(bounds.xmax - bounds.xmin, bounds.ymax - bounds.ymin);
  const double tolerance = 1e-10 * scale;
  const double cellSize = std::sqrt(material.area() / std::max(1, n));
  const EdgeGrid grid(material, 2.0 * cellSize);

  // Every cell's pieces: pieceStart[c] .. pieceStart[c+1] in `pieces`, its own piece first.
  std::vector<Piece> pieces;
  pieces.reserve(static_cast<std::size_t>(n) + 64);
  std::vector<int> pieceStart(static_cast<std::size_t>(n) + 1, 0);
  std::vector<char> nearBoundary(static_cast<std::size_t>(n), 0);
  std::vector<int> nearIds;
  std::vector<Edge> near;
  for (int c = 0; c < n; ++c) {
    const LabelledPolygon& cell = convexCells[static_cast<std::size_t>(c)];
    Box box{1e300, 1e300, -1e300, -1e300};
    for (const Point2& v : cell.vertex)
      box = {std::min(box.xmin, v.x), std::min(box.ymin, v.y), std::max(box.xmax, v.x),
             std::max(box.ymax, v.y)};
    box = {box.xmin - tolerance, box.ymin - tolerance, box.xmax + tolerance, box.ymax + tolerance};
    grid.near(box, nearIds);
    near.clear();
    for (int e : nearIds) {
      const Edge& edge = grid.edge(e);
      if (std::max(edge.a.x, edge.b.x) >= box.xmin && std::min(edge.a.x, edge.b.x) <= box.xmax &&
          std::max(edge.a.y, edge.b.y) >= box.ymin && std::min(edge.a.y, edge.b.y) <= box.ymax)
        near.push_back(edge);
    }
    if (near.empty()) {
      pieces.push_back({{cell}});
    } else {
      nearBoundary[static_cast<std::size_t>(c)] = 1;
      auto own = clipCell(cell, nuclei[static_cast<std::size_t>(c)], near, material, tolerance);
      if (own.empty())
        throw std::runtime_error("cell " + std::to_string(c) + " has no material around it");
      for (auto& piece : own)
        pieces.push_back(std::move(piece));
    }
    pieceStart[static_cast<std::size_t>(c) + 1] = static_cast<int>(pieces.size());
  }
  std::vector<int> pieceCell(pieces.size());
  for (int c = 0; c < n; ++c)
    for (int p = pieceStart[c]; p < pieceStart[c + 1]; ++p)
      pieceCell[static_cast<std::size_t>(p)] = c;

  // The piece of cell `across` on the other side of edge (a, b) of a piece of cell `from`.
  auto counterpart = [&](int from, int across, const Point2& a, const Point2& b) {
    if (pieceStart[across + 1] - pieceStart[across] == 1)
      return pieceStart[across];
    const Point2 middle{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
    for (int p = pieceStart[across]; p < pieceStart[across + 1]; ++p)
      for (const auto& ring : pieces[static_cast<std::size_t>(p)].rings)
        for (std::size_t k = 0; k < ring.vertex.size(); ++k)
          if (ring.label[k] == from &&
              distanceToSegment(middle, ring.vertex[k],
                                ring.vertex[(k + 1) % ring.vertex.size()]) <= 10.0 * tolerance)
            return p;
    return -1;
  };
  // Visits every edge between cells: (piece, ring, edge index, neighbour, its piece).
  auto forEachFacet = [&](int piece, auto&& visit) {
    const int c = pieceCell[static_cast<std::size_t>(piece)];
    for (const auto& ring : pieces[static_cast<std::size_t>(piece)].rings)
      for (std::size_t k = 0; k < ring.vertex.size(); ++k) {
        const int j = ring.label[k];
        if (j < 0)
          continue;
        const Point2& a = ring.vertex[k];
        const Point2& b = ring.vertex[(k + 1) % ring.vertex.size()];
        const int other = counterpart(c, j, a, b);
        if (other >= 0)
          visit(other, std::hypot(b.x - a.x, b.y - a.y));
      }
  };

  // Pieces cut off their nucleus go to the neighbour across their longest facet with a piece
  // that has an owner; a piece with none after every round stays with its cell.
  std::vector<int> owner(pieces.size(), -1);
  for (int c = 0; c < n; ++c)
    owner[static_cast<std::size_t>(pieceStart[c])] = c;
  for (bool changed = true; changed;) {
    changed = false;
    for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
      if (owner[static_cast<std::size_t>(p)] >= 0)
        continue;
      std::vector<std::pair<int, double>> shared;
      forEachFacet(p, [&](int other, double length) {
        const int o = owner[static_cast<std::size_t>(other)];
        if (o < 0)
          return;
        auto it = std::find_if(shared.begin(), shared.end(),
                               [&](const auto& entry) { return entry.first == o; });
        if (it == shared.end())
          shared.emplace_back(o, length);
        else
          it->second += length;
      });
      if (shared.empty())
        continue;
      owner[static_cast<std::size_t>(p)] =
          std::max_element(shared.begin(), shared.end(), [](const auto& x, const auto& y) {
            return x.second < y.second || (x.second == y.second && x.first > y.first);
          })->first;
      changed = true;
    }
  }
  for (std::size_t p = 0; p < pieces.size(); ++p)
    if (owner[p] < 0)
      owner[p] = pieceCell[p];

  // Each cell's polygon: its own piece, then the pieces it was given.
  std::vector<std::vector<int>> given(static_cast<std::size_t>(n));
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p)
    if (owner[static_cast<std::size_t>(p)] != pieceCell[static_cast<std::size_t>(p)] ||
        p != pieceStart[pieceCell[static_cast<std::size_t>(p)]])
      given[static_cast<std::size_t>(owner[static_cast<std::size_t>(p)])].push_back(p);
  Lattice lattice;
  lattice.cellArea.resize(static_cast<std::size_t>(n));
  lattice.polarMoment.resize(static_cast<std::size_t>(n));
  lattice.polygonOffset.reserve(static_cast<std::size_t>(n) + 1);
  lattice.polygonOffset.assign(1, 0);
  lattice.polygonVertex.reserve(6 * static_cast<std::size_t>(n) + 64);
  for (int c = 0; c < n; ++c) {
    std::vector<const LabelledPolygon*> rings;
    auto add = [&](int p) {
      for (const auto& ring : pieces[static_cast<std::size_t>(p)].rings)
        rings.push_back(&ring);
    };
    if (owner[static_cast<std::size_t>(pieceStart[c])] == c)
      add(pieceStart[c]);
    for (int p : given[static_cast<std::size_t>(c)])
      add(p);
    const std::vector<Point2> loop = bridgedLoop(rings, tolerance);
    const int count = static_cast<int>(loop.size());
    lattice.cellArea[static_cast<std::size_t>(c)] = polygonArea(loop.data(), count);
    lattice.polarMoment[static_cast<std::size_t>(c)] =
        polygonPolarMoment(loop.data(), count, nuclei[static_cast<std::size_t>(c)]);
    lattice.polygonVertex.insert(lattice.polygonVertex.end(), loop.begin(), loop.end());
    lattice.polygonOffset.push_back(static_cast<std::int64_t>(lattice.polygonVertex.size()));
  }

  // Facets between owners, seen from both sides: (from, to, length).
  std::vector<std::tuple<int, int, double>> facets;
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
    const int from = owner[static_cast<std::size_t>(p)];
    forEachFacet(p, [&](int other, double length) {
      const int to = owner[static_cast<std::size_t>(other)];
      if (to != from)
        facets.emplace_back(from, to, length);
    });
  }
  std::sort(facets.begin(), facets.end());
  // Sums per ordered pair, then a link where both sides see the facet.
  std::vector<std::tuple<int, int, double>> sums;
  for (const auto& [from, to, length] : facets) {
    if (!sums.empty() && std::get<0>(sums.back()) == from && std::get<1>(sums.back()) == to)
      std::get<2>(sums.back()) += length;
    else
      sums.emplace_back(from, to, length);
  }
  for (const auto& [i, j, length] : sums) {
    if (j < i)
      continue;
    const auto it = std::lower_bound(sums.begin(), sums.end(), std::make_tuple(j, i, -1.0));
    if (it == sums.end() || std::get<0>(*it) != j || std::get<1>(*it) != i)
      continue;
    const double h = 0.5 * (length + std::get<2>(*it));
    if (!(h > tolerance))
      continue;
    const bool check =
        nearBoundary[static_cast<std::size_t>(i)] || nearBoundary[static_cast<std::size_t>(j)] ||
        !given[static_cast<std::size_t>(i)].empty() || !given[static_cast<std::size_t>(j)].empty();
    if (check && material.segmentTouchesBoundary(nuclei[static_cast<std::size_t>(i)],
                                                 nuclei[static_cast<std::size_t>(j)], tolerance))
      continue;
    lattice.linkNode1.push_back(i);
    lattice.linkNode2.push_back(j);
    lattice.facetLength.push_back(h);
  }
  lattice.nucleus = std::move(nuclei);
  releaseSpareCapacity(lattice);
  return lattice;
}

} // namespace fracsim
