#include "sdg/spatial/edge_box_tree.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <type_traits>
#include <iterator>
#include <utility>

namespace sdg {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using TreePoint = bg::model::point<double, 3, bg::cs::cartesian>;
using TreeBox = bg::model::box<TreePoint>;
using TreeEntry = std::pair<TreeBox, std::size_t>;  // (the entry's box, entry id)

namespace {

TreeBox tree_box(const Box& b) {
  return {TreePoint(b.lo[0], b.lo[1], b.lo[2]), TreePoint(b.hi[0], b.hi[1], b.hi[2])};
}

// What the tree sorts by, with FlatBoxes::kThicken: the entry's box, each side
// at least an eighth of its longest side. The boxes of flat geometry (faces in
// a coordinate plane, as on a scanned cube) have no volume, so the R-tree's split and
// choose-subtree heuristics, which compare volumes, see only ties and build a
// tree whose query visits most of its nodes. The thickened box contains the
// entry's box, so a query of the tree finds every entry whose own box meets
// the query box; query() then keeps exactly those.
struct ThickenedBox {
  using result_type = TreeBox;
  bool thicken = false;  // off: the entry's box itself (boxes with a volume, such as reach boxes)
  TreeBox operator()(const TreeEntry& e) const {
    if (!thicken) return e.first;
    const TreePoint& lo = e.first.min_corner();
    const TreePoint& hi = e.first.max_corner();
    const double side[3] = {hi.get<0>() - lo.get<0>(), hi.get<1>() - lo.get<1>(), hi.get<2>() - lo.get<2>()};
    const double least = std::max({side[0], side[1], side[2]}) / 8;
    TreeBox b = e.first;
    auto widen = [&](auto axis, double s) {
      constexpr std::size_t k = decltype(axis)::value;
      if (s >= least) return;
      b.min_corner().set<k>(lo.get<k>() - (least - s) / 2);
      b.max_corner().set<k>(hi.get<k>() + (least - s) / 2);
    };
    widen(std::integral_constant<std::size_t, 0>{}, side[0]);
    widen(std::integral_constant<std::size_t, 1>{}, side[1]);
    widen(std::integral_constant<std::size_t, 2>{}, side[2]);
    return b;
  }
};

}  // namespace

// Nodes of at most 8 entries: the quadratic split's cost grows with the square
// of the node size, and Step 7 inserts every new edge and face. query() sorts
// what it reports, so the tree's shape changes no answer.
using Parameters = bgi::quadratic<8>;
using Rtree = bgi::rtree<TreeEntry, Parameters, ThickenedBox>;

struct EdgeBoxTree::Tree {
  Rtree rtree;
};

EdgeBoxTree::EdgeBoxTree(FlatBoxes flat)
    : tree_(std::make_unique<Tree>(Tree{Rtree(Parameters(), ThickenedBox{flat == FlatBoxes::kThicken})})) {}

EdgeBoxTree::EdgeBoxTree(const std::vector<std::pair<EdgeKey, Box>>& entries) {
  std::vector<TreeEntry> boxes;
  boxes.reserve(entries.size());
  for (const auto& [edge, box] : entries) {
    boxes.push_back({tree_box(box), edges_.size()});
    edges_.push_back(edge);
  }
  tree_ = std::make_unique<Tree>(Tree{Rtree(boxes.begin(), boxes.end(), Parameters(), ThickenedBox())});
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
  // same test as boxes_intersect; the tree answers for the thickened boxes,
  // the entry's own box decides.
  const TreeBox q = tree_box(query);
  tree_->rtree.query(bgi::intersects(q), boost::make_function_output_iterator([&](const TreeEntry& e) {
                       if (bg::intersects(e.first, q)) out.push_back(edges_[e.second]);
                     }));
  std::sort(out.begin() + std::ptrdiff_t(first), out.end());
  out.erase(std::unique(out.begin() + std::ptrdiff_t(first), out.end()), out.end());
}

}  // namespace sdg
