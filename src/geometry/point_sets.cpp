#include "fracsim/geometry/tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fracsim {

namespace {

/// Uniform double in [0, 1) from the top 53 bits, identical on every platform (unlike
/// std::uniform_real_distribution, whose algorithm the standard leaves open).
double unitUniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Number of whole pitches in a length, or -1 when the pitch does not divide it.
long wholePitches(double length, double pitch) {
  const double ratio = length / pitch;
  const long count = std::lround(ratio);
  return (count >= 1 && std::abs(ratio - static_cast<double>(count)) <= 1e-9 * ratio) ? count : -1;
}

/// Position of cell (x, y) of a 2^order x 2^order grid along the Hilbert curve through it.
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y, int order) {
  std::uint64_t index = 0;
  for (std::uint32_t half = 1u << (order - 1); half > 0; half >>= 1) {
    const std::uint32_t rx = (x & half) ? 1 : 0, ry = (y & half) ? 1 : 0;
    index += static_cast<std::uint64_t>(half) * half * ((3 * rx) ^ ry);
    if (ry == 0) { // rotate the quadrant so that the curve runs on through it
      if (rx == 1) {
        x = half - 1 - (x & (half - 1));
        y = half - 1 - (y & (half - 1));
      }
      std::swap(x, y);
    }
    x &= half - 1;
    y &= half - 1;
  }
  return index;
}

/// The points in the order of a Hilbert curve through `domain` (stable for equal keys). An
/// elongated domain is a row of near-squares (as many as its aspect ratio, rounded up, each at
/// most as long as the domain is wide) along its long side, each with its own curve: a curve
/// starts in one corner of its piece and ends in the next corner along the row, where the next
/// piece's begins, so the order never jumps across the domain or into empty space.
void sortAlongHilbertCurve(std::vector<Point2>& points, const Box& domain) {
  constexpr int order = 16;
  const double cells = static_cast<double>(1u << order);
  const double width = domain.xmax - domain.xmin, height = domain.ymax - domain.ymin;
  const bool alongX = width >= height;
  const double side = alongX ? height : width, length = alongX ? width : height;
  if (!(side > 0.0))
    return;
  const double pieces = std::max(1.0, std::ceil(length / side - 1e-9));
  const double piece = length / pieces;
  auto cell = [&](double t) {
    return static_cast<std::uint32_t>(std::clamp(std::floor(t * cells), 0.0, cells - 1.0));
  };
  std::vector<std::pair<std::uint64_t, int>> keys(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double along = (alongX ? points[i].x - domain.xmin : points[i].y - domain.ymin) / piece;
    const double across = (alongX ? points[i].y - domain.ymin : points[i].x - domain.xmin) / side;
    const double which = std::clamp(std::floor(along), 0.0, pieces - 1.0);
    const std::uint64_t index = hilbertIndex(cell(along - which), cell(across), order);
    keys[i] = {(static_cast<std::uint64_t>(which) << (2 * order)) | index, static_cast<int>(i)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<Point2> sorted(points.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
    sorted[i] = points[static_cast<std::size_t>(keys[i].second)];
  points = std::move(sorted);
}

} // namespace

namespace {

/// Random sequential addition in `domain` of round(area / cellSize^2) nuclei for which
/// `accept` holds (the material of a specimen; anywhere in a box).
template <class Accept>
std::vector<Point2> sequentialAddition(const Box& domain, double area, double cellSize,
                                       double minDistance, std::uint64_t seed, Accept&& accept) {
  if (!(minDistance > 0.0) || !(cellSize > 0.0))
    throw std::invalid_argument("the cell size and the minimum distance must be positive");
  const long target = std::max(1L, std::lround(area / (cellSize * cellSize)));
  // A background grid of pitch minDistance/sqrt(2) holds at most one nucleus per bin, so the
  // distance check looks at the 5 x 5 bins around a candidate: linear cost overall.
  const double pitch = minDistance / std::sqrt(2.0);
  const long nx = std::max(1L, static_cast<long>(std::ceil((domain.xmax - domain.xmin) / pitch)));
  const long ny = std::max(1L, static_cast<long>(std::ceil((domain.ymax - domain.ymin) / pitch)));
  if (static_cast<double>(nx) * static_cast<double>(ny) > 4.0e8)
    throw std::runtime_error("the minimum distance is too small for the domain (" +
                             std::to_string(nx) + " x " + std::to_string(ny) + " search bins)");
  std::vector<int> bin(static_cast<std::size_t>(nx * ny), -1);
  std::vector<Point2> nuclei;
  nuclei.reserve(static_cast<std::size_t>(target));
  std::mt19937_64 rng(seed);
  const double d2 = minDistance * minDistance;
  const long maxAttempts = 1000 * target + 10000;
  for (long attempt = 0; attempt < maxAttempts && static_cast<long>(nuclei.size()) < target;
       ++attempt) {
    const Point2 p{domain.xmin + unitUniform(rng) * (domain.xmax - domain.xmin),
                   domain.ymin + unitUniform(rng) * (domain.ymax - domain.ymin)};
    const long bx = std::min(nx - 1, static_cast<long>((p.x - domain.xmin) / pitch));
    const long by = std::min(ny - 1, static_cast<long>((p.y - domain.ymin) / pitch));
    bool free = bin[static_cast<std::size_t>(by * nx + bx)] < 0;
    for (long jy = std::max(0L, by - 2); free && jy <= std::min(ny - 1, by + 2); ++jy)
      for (long jx = std::max(0L, bx - 2); free && jx <= std::min(nx - 1, bx + 2); ++jx) {
        const int other = bin[static_cast<std::size_t>(jy * nx + jx)];
        if (other < 0)
          continue;
        const double dx = nuclei[other].x - p.x, dy = nuclei[other].y - p.y;
        free = dx * dx + dy * dy >= d2;
      }
    if (!free || !accept(p))
      continue;
    bin[static_cast<std::size_t>(by * nx + bx)] = static_cast<int>(nuclei.size());
    nuclei.push_back(p);
  }
  if (static_cast<long>(nuclei.size()) < target)
    throw std::runtime_error("random sequential addition placed only " +
                             std::to_string(nuclei.size()) + " of " + std::to_string(target) +
                             " nuclei at the minimum distance; lower it");
  sortAlongHilbertCurve(nuclei, domain);
  return nuclei;
}

} // namespace

std::vector<Point2> randomNuclei(const Box& domain, double cellSize, double minDistance,
                                 std::uint64_t seed) {
  return sequentialAddition(domain, domain.area(), cellSize, minDistance, seed,
                            [](const Point2&) { return true; });
}

std::vector<Point2> randomNuclei(const MaterialRegion& material, double cellSize,
                                 double minDistance, std::uint64_t seed) {
  const double margin = 1e-6 * minDistance;
  return sequentialAddition(material.bounds(), material.area(), cellSize, minDistance, seed,
                            [&](const Point2& p) { return material.containsInterior(p, margin); });
}

std::vector<Point2> lloydRelaxation(std::vector<Point2> nuclei, const Box& domain, int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const Lattice cells = clippedVoronoi(nuclei, domain);
    for (int c = 0; c < cells.numNodes(); ++c)
      nuclei[c] =
          polygonCentroid(&cells.polygonVertex[cells.polygonOffset[c]], cells.numCellVertices(c));
  }
  return nuclei;
}

std::vector<Point2> lloydRelaxation(std::vector<Point2> nuclei, const MaterialRegion& material,
                                    int iterations) {
  for (int it = 0; it < iterations; ++it) {
    const Lattice cells = clippedVoronoi(nuclei, material);
    for (int c = 0; c < cells.numNodes(); ++c) {
      const Point2 centroid =
          polygonCentroid(&cells.polygonVertex[cells.polygonOffset[c]], cells.numCellVertices(c));
      if (material.containsInterior(centroid, 0.0))
        nuclei[c] = centroid;
    }
  }
  return nuclei;
}

std::vector<Point2> nodesInMaterial(const std::vector<Point2>& nodes,
                                    const MaterialRegion& material) {
  const Box bounds = material.bounds();
  const double margin = 1e-9 * std::max(bounds.xmax - bounds.xmin, bounds.ymax - bounds.ymin);
  std::vector<Point2> kept;
  for (const Point2& p : nodes)
    if (material.containsInterior(p, margin))
      kept.push_back(p);
  return kept;
}

std::vector<Point2> squareLatticeNodes(const Box& domain, double spacing) {
  const long nx = wholePitches(domain.xmax - domain.xmin, spacing);
  const long ny = wholePitches(domain.ymax - domain.ymin, spacing);
  if (nx < 0 || ny < 0)
    throw std::invalid_argument("the spacing must divide the domain's width and height");
  std::vector<Point2> nodes;
  nodes.reserve(static_cast<std::size_t>(nx * ny));
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i)
      nodes.push_back({domain.xmin + (static_cast<double>(i) + 0.5) * spacing,
                       domain.ymin + (static_cast<double>(j) + 0.5) * spacing});
  return nodes;
}

std::vector<Point2> triangularLatticeNodes(const Box& domain, double spacing) {
  const long nx = wholePitches(domain.xmax - domain.xmin, spacing);
  if (nx < 2)
    throw std::invalid_argument("the spacing must divide the domain's width (twice at least)");
  const double rowPitch = spacing * std::sqrt(3.0) / 2.0;
  const double height = domain.ymax - domain.ymin;
  const long ny = static_cast<long>(std::floor(height / rowPitch + 1e-9));
  if (ny < 1)
    throw std::invalid_argument("the spacing exceeds the domain's height");
  const double y0 = domain.ymin + 0.5 * (height - static_cast<double>(ny - 1) * rowPitch);
  std::vector<Point2> nodes;
  nodes.reserve(static_cast<std::size_t>(ny * nx));
  for (long j = 0; j < ny; ++j) {
    const bool odd = (j % 2) == 1;
    for (long i = 0; i < (odd ? nx - 1 : nx); ++i)
      nodes.push_back({domain.xmin + (static_cast<double>(i) + (odd ? 1.0 : 0.5)) * spacing,
                       y0 + static_cast<double>(j) * rowPitch});
  }
  return nodes;
}

} // namespace fracsim
