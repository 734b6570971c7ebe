// A dynamic index of edges by conservative boxes (Rule 1 and, later, every
// step that adds edges and must test them against the current graph).
//
// Each inserted edge carries a box (normally segment_reach_box of the edge).
// query() returns, without duplicates and sorted, EVERY inserted edge whose box
// meets the query box: boxes live in a hierarchy of hashed uniform grids, one
// level per power of two of the box's extent, registered in every cell they
// meet; a query visits, on each level, every cell its box meets (or, when that
// is more work, every entry of the level). Two boxes that share a point x both
// meet the cell of x on the entry's level, so nothing can be missed.
#pragma once

#include "sdg/graph/sdg.hpp"
#include "sdg/spatial/box.hpp"

#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace sdg {

class SegmentGrid {
 public:
  void insert(const EdgeKey& edge, const Box& box);
  // Appends every inserted edge whose box meets `query` (sorted, no repeats;
  // an edge inserted twice is reported once).
  void query(const Box& query, std::vector<EdgeKey>& out) const;
  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    EdgeKey edge;
    Box box;
  };
  struct Cell {
    std::int64_t i, j, k;
    bool operator==(const Cell& o) const { return i == o.i && j == o.j && k == o.k; }
  };
  struct CellHash {
    std::size_t operator()(const Cell& c) const {
      return std::size_t(std::uint64_t(c.i) * 73856093u ^ std::uint64_t(c.j) * 19349663u ^ std::uint64_t(c.k) * 83492791u);
    }
  };
  struct Level {
    double cell_size;
    std::vector<std::size_t> members;  // entry ids on this level
    std::unordered_map<Cell, std::vector<std::size_t>, CellHash> cells;
  };
  static std::int64_t cell_coordinate(double x, double cell_size);

  std::vector<Entry> entries_;
  std::map<int, Level> levels_;
  mutable std::vector<std::uint64_t> seen_;  // query stamps, one per entry
  mutable std::uint64_t stamp_ = 0;
};

}  // namespace sdg
