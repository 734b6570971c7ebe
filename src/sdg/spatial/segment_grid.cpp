#include "sdg/spatial/segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdg {

std::int64_t SegmentGrid::cell_coordinate(double x, double cell_size) {
  // floor(x / s) is monotone in x (rounded division is monotone), which is all
  // the completeness argument needs: x in [lo, hi] implies its cell in [c(lo), c(hi)].
  const double c = std::floor(x / cell_size);
  if (!(std::fabs(c) < 4e18)) throw std::overflow_error("SegmentGrid: coordinate range too large for the grid");
  return std::int64_t(c);
}

void SegmentGrid::insert(const EdgeKey& edge, const Box& box) {
  double extent = 0;
  for (int k = 0; k < 3; ++k) extent = std::max(extent, box.hi[k] - box.lo[k]);
  int exponent = 0;
  std::frexp(extent > 0 ? extent : 1e-300, &exponent);  // extent < 2^exponent
  auto [it, created] = levels_.try_emplace(exponent);
  Level& level = it->second;
  if (created) level.cell_size = std::ldexp(1.0, exponent);
  const std::size_t id = entries_.size();
  entries_.push_back({edge, box});
  seen_.push_back(0);
  level.members.push_back(id);
  const double s = level.cell_size;
  for (std::int64_t i = cell_coordinate(box.lo[0], s); i <= cell_coordinate(box.hi[0], s); ++i)
    for (std::int64_t j = cell_coordinate(box.lo[1], s); j <= cell_coordinate(box.hi[1], s); ++j)
      for (std::int64_t k = cell_coordinate(box.lo[2], s); k <= cell_coordinate(box.hi[2], s); ++k)
        level.cells[{i, j, k}].push_back(id);
}

void SegmentGrid::query(const Box& query, std::vector<EdgeKey>& out) const {
  const std::size_t first = out.size();
  ++stamp_;
  auto consider = [&](std::size_t id) {
    if (seen_[id] == stamp_) return;
    seen_[id] = stamp_;
    if (boxes_intersect(entries_[id].box, query)) out.push_back(entries_[id].edge);
  };
  for (const auto& [exponent, level] : levels_) {
    const double s = level.cell_size;
    std::int64_t lo[3], hi[3];
    double cells = 1;
    for (int k = 0; k < 3; ++k) {
      lo[k] = cell_coordinate(query.lo[k], s);
      hi[k] = cell_coordinate(query.hi[k], s);
      cells *= double(hi[k] - lo[k] + 1);
    }
    if (cells > double(level.members.size())) {
      for (std::size_t id : level.members) consider(id);
      continue;
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
          const auto cell = level.cells.find({i, j, k});
          if (cell == level.cells.end()) continue;
          for (std::size_t id : cell->second) consider(id);
        }
  }
  std::sort(out.begin() + std::ptrdiff_t(first), out.end());
  out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

}  // namespace sdg
