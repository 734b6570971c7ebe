// A dynamic index of edges by conservative boxes (Rule 1 and every step that
// adds edges and must test them against the current graph; FaceBoxTree reuses it
// for the faces of Rule 10).
//
// Each inserted edge carries a box (normally segment_reach_box of the edge).
// query() returns, without duplicates and sorted, exactly the inserted edges
// whose box meets the query box: the boxes live in an R-tree (Boost.Geometry,
// quadratic splits), and each box the tree reports is tested itself. A tree
// made with FlatBoxes::kThicken sorts its boxes by thickened copies (no side
// shorter than an eighth of the longest), so that flat boxes (faces in a
// coordinate plane) have a volume to compare. The tree's shape depends on the
// insertion order, its answer does not: the result is sorted.
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/spatial/box.hpp"

#include <memory>
#include <vector>

namespace sdg {

// kThicken for indices of boxes that may be flat (FaceBoxTree); reach boxes of
// edges always have a volume and are cheaper to index as they are.
enum class FlatBoxes { kAsTheyAre, kThicken };

class EdgeBoxTree {
 public:
  explicit EdgeBoxTree(FlatBoxes flat = FlatBoxes::kAsTheyAre);
  // The same as inserting each entry, built at once (R-tree bulk loading).
  explicit EdgeBoxTree(const std::vector<std::pair<EdgeKey, Box>>& entries);
  ~EdgeBoxTree();
  EdgeBoxTree(EdgeBoxTree&&) noexcept;
  EdgeBoxTree& operator=(EdgeBoxTree&&) noexcept;

  void insert(const EdgeKey& edge, const Box& box);
  // Appends every inserted edge whose box meets `query` (sorted, no repeats;
  // an edge inserted twice is reported once).
  void query(const Box& query, std::vector<EdgeKey>& out) const;
  std::size_t size() const { return edges_.size(); }

 private:
  struct Tree;  // the R-tree, kept out of this widely included header
  std::unique_ptr<Tree> tree_;
  std::vector<EdgeKey> edges_;  // by entry id
};

}  // namespace sdg
