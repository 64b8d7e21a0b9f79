#pragma once
// Lists of values per row in compressed form (a start per row and one flat array), built by
// counting: what the lattice's neighbour lists and the link system's node-to-link incidence
// both are.

#include <vector>

namespace fracsim {

/// Row r's values are value[start[r] .. start[r + 1]), in the order they were visited.
struct CompressedRows {
  std::vector<int> start, value;
};

/// The compressed rows of the (row, value) pairs that `visitAll(add)` passes to add(row, value),
/// rows in [0, numRows). visitAll runs twice (a count, then the fill) and must visit the same
/// pairs in the same order both times.
template <class VisitAll> CompressedRows compressedRows(int numRows, const VisitAll& visitAll) {
  CompressedRows rows;
  rows.start.assign(static_cast<std::size_t>(numRows) + 1, 0);
  visitAll([&](int row, int) { ++rows.start[static_cast<std::size_t>(row) + 1]; });
  for (int r = 0; r < numRows; ++r)
    rows.start[r + 1] += rows.start[r];
  rows.value.resize(static_cast<std::size_t>(rows.start[numRows]));
  std::vector<int> next(rows.start.begin(), rows.start.end() - 1);
  visitAll([&](int row, int value) { rows.value[static_cast<std::size_t>(next[row]++)] = value; });
  return rows;
}

} // namespace fracsim
