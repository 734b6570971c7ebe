#include "sdg/spatial/edge_box_tree.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <iterator>
#include <utility>

namespace sdg {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using TreePoint = bg::model::point<double, 3, bg::cs::cartesian>;
using TreeBox = bg::model::box<TreePoint>;
using TreeEntry = std::pair<TreeBox, std::size_t>;  // (box, entry id)

struct EdgeBoxTree::Tree {
  bgi::rtree<TreeEntry, bgi::quadratic<16>> rtree;
};

namespace {

TreeBox tree_box(const Box& b) {
  return {TreePoint(b.lo[0], b.lo[1], b.lo[2]), TreePoint(b.hi[0], b.hi[1], b.hi[2])};
}

}  // namespace

EdgeBoxTree::EdgeBoxTree() : tree_(std::make_unique<Tree>()) {}

EdgeBoxTree::EdgeBoxTree(const std::vector<std::pair<EdgeKey, Box>>& entries) {
  std::vector<TreeEntry> boxes;
  boxes.reserve(entries.size());
  for (const auto& [edge, box] : entries) {
    boxes.push_back({tree_box(box), edges_.size()});
    edges_.push_back(edge);
  }
  tree_ = std::make_unique<Tree>(Tree{{boxes.begin(), boxes.end()}});
}
EdgeBoxTree::~EdgeBoxTree() = default;
EdgeBoxTree::EdgeBoxTree(EdgeBoxTree&&) noexcept = default;
EdgeBoxTree& EdgeBoxTree::operator=(EdgeBoxTree&&) noexcept = default;

void EdgeBoxTree::insert(const EdgeKey& edge, const Box& box) {
  tree_->rtree.insert({tree_box(box), edges_.size()});
  edges_.push_back(edge);
}

void EdgeBoxTree::query(const Box& query, std::vector<EdgeKey>& out) const {
  const std::size_t first = out.size();
  // bgi::intersects on boxes: closed boxes that share at least one point, the
  // same test as boxes_intersect.
  tree_->rtree.query(bgi::intersects(tree_box(query)),
                     boost::make_function_output_iterator([&](const TreeEntry& e) { out.push_back(edges_[e.second]); }));
  std::sort(out.begin() + std::ptrdiff_t(first), out.end());
  out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

}  // namespace sdg
