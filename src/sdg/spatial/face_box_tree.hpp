// A dynamic index of triangles by conservative boxes (Rule 10): the R-tree of
// EdgeBoxTree, keyed by face id. query() returns EVERY
// inserted face whose box meets the query box (sorted, no repeats), so a face
// it does not return is disjoint from the query box (spatial/box.hpp).
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/rational.hpp"
#include "sdg/spatial/edge_box_tree.hpp"

#include <vector>

namespace sdg {

// The box of the closed triangle f (the union of its corners' boxes).
Box triangle_box(const std::vector<Point3>& points, const Face& f);
// The same from the points' stored enclosures.
Box triangle_box(const EnclosedPoints& points, const Face& f);

class FaceBoxTree {
 public:
  void insert(std::size_t face_id, const Box& box) { tree_.insert({face_id, face_id}, box); }
  void query(const Box& box, std::vector<std::size_t>& out) const;

 private:
  EdgeBoxTree tree_{FlatBoxes::kThicken};  // entry (id, id) stands for face id; faces in a plane have flat boxes
};

}  // namespace sdg
