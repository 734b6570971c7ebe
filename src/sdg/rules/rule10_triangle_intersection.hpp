// Rule 10 (Triangle Intersection Rule), Mencl & Müller: "Triangles may not
// intersect each other."
//
// Reading (docs/spec/rule10.md): two closed triangles of a mesh always meet in
// their common vertex or common edge; that is not an intersection. They
// intersect when they meet anywhere else:
// - no common vertex: the closed triangles meet at all;
// - one common vertex v (f = vab, g = vcd): segment ab meets g or segment cd
//   meets f (T∩G is convex and v is a corner of both, so any other common
//   point drags one of these two segments into the other triangle);
// - a common edge uv (f = uva, g = uvb): a and b are coplanar with uv and on
//   the same side of it (the two faces fold onto each other);
// - the same three vertices: not an intersection (the caller never inserts a
//   face twice).
// Every test is an exact CGAL predicate (filtered, exact fallback; Epick on
// exact double images of the points, or Epeck on the rationals).
//
// Brute form: the candidate against every face of FT. Indexed form: a
// FaceBoxTree over the boxes of the faces of FT; faces with disjoint boxes are
// disjoint. Both test faces in increasing id and report the first violator.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/rules/verdict.hpp"
#include "sdg/spatial/face_box_tree.hpp"
#include "sdg/steps/step7_face_set.hpp"

#include <memory>
#include <vector>

namespace sdg {

// The exact intersection test over a fixed point set (its CGAL points kept
// once). The test is invariant under a uniform positive scaling, so it runs on
// the exact double images of the points with Epick when they exist
// (exact/exact_doubles.hpp), else on the rationals with Epeck; `lazy_exact`
// forces the second (the tests compare the two).
class TriangleIntersection {
 public:
  enum class Route { automatic, lazy_exact };
  explicit TriangleIntersection(const std::vector<Point3>& points, Route route = Route::automatic);
  ~TriangleIntersection();
  TriangleIntersection(const TriangleIntersection&) = delete;
  TriangleIntersection& operator=(const TriangleIntersection&) = delete;

  // True when the closed triangles f and g meet outside their common
  // vertices and edge. Precondition: f and g are non-degenerate.
  bool intersect(const Face& f, const Face& g) const;
  // True when the Epick route on exact double images was taken.
  bool on_double_images() const;

 private:
  struct Points;
  std::unique_ptr<Points> points_;
};

Verdict rule10_triangle_intersection_brute(const FaceSet& faces, const Face& candidate,
                                           const TriangleIntersection& test);

// Precondition: every face of `faces` is in `index` under its triangle_box.
Verdict rule10_triangle_intersection_indexed(const std::vector<Point3>& points, const FaceSet& faces,
                                             const Face& candidate, const TriangleIntersection& test,
                                             const FaceBoxTree& index);

}  // namespace sdg
