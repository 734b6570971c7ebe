// Definition 5 (Optimal triangulation around a point p), Mencl & Müller: "A
// triangulation around a point p is optimal if there is no non-selfintersecting
// triangulation where the sum of all angles between its incident triangles is
// higher than Σ_j arc(f_left_j, e_j, f_right_j) over the edges e_j at p with
// card{f : f is face at e_j} = 2", arc being the smaller dihedral angle;
// "all triangles have to be non-degenerate"; when the triangulation is not yet
// closed, "the optimal triangulation is computed by preserving the already
// inserted triangles and by taking the remaining edges to complete [it] by
// maximizing the above mentioned sum".
//
// Reading (docs/spec/def5.md):
// - A triangulation around p is a set of triangles p x y, x ≠ y neighbours of p
//   in the current graph (xy need not be an edge yet: it is the closing edge),
//   non-degenerate, at most two at each edge px (Rule 9; f_left, f_right), no
//   two intersecting (Rule 10's exact test: common vertices/edges allowed).
//   Equivalently a subgraph of maximum degree 2 on the link N(p).
// - Its value is Σ over neighbours x with exactly two triangles p x y, p x z of
//   the interior dihedral angle at px between them (0° folded, 180° flat).
// - Completions keep the inserted triangles (the faces of FT at p). Under
//   the reading def5_completion = every_triangle nothing else (Rules 11–13)
//   restricts them: Definition 5 names only the above; under
//   admitted_triangles Step 7 also leaves out the triangles its rules before
//   Rule 14 refuse at that moment (set_excluded).
// - Ties are real (a flat fan): the value is compared exactly
//   (exact/angle_sum.hpp), and a triangle is "in an optimal triangulation" when
//   SOME optimal completion contains it — no tie order is needed.
//
// Search: depth-first over the admissible triangles in lexicographic order of
// (x, y), include before exclude, with branch and bound: the value so far plus,
// per neighbour, the best it can still gain (a certified upper bound: the
// largest remaining dihedral angle for one missing triangle, π for two).
// Rule 14's question costs two searches: the optimum V* of the kept set (once
// per kept set, cached), then a search among completions containing p x y
// that stops at the first one reaching V* and prunes every subtree whose bound
// is certainly below V*.
// Correct for any degree d; the worst case visits every admissible completion
// (exponential in d), the bound prunes most of them (docs/spec/def5.md gives
// measured counts). The exhaustive form visits every admissible completion.
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/exact/angle_sum.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/graph/sdg.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

namespace sdg {

class TriangulationAroundPoint {
 public:
  // neighbours: N(p), sorted. `test` must outlive this object.
  TriangulationAroundPoint(const EnclosedPoints& points, std::size_t p, std::vector<std::size_t> neighbours,
                           const TriangleIntersection& test);

  std::size_t point() const { return p_; }
  const std::vector<std::size_t>& neighbours() const { return neighbours_; }

  // N(p) grew (Step 7 added closing edges at p): the kept set is cleared (set it
  // again); the memoised angles and intersection tests, keyed by point
  // indices, stay valid and are kept.
  void set_neighbours(std::vector<std::size_t> neighbours);

  // The inserted triangles at p, each as the pair of its other corners (point
  // indices, both in N(p)). Precondition: they form a triangulation around p.
  void set_kept(const std::vector<EdgeKey>& kept);

  // Triangles p x y (as x < y) no completion may use (reading
  // def5_completion = admitted_triangles: those Step 7's rules before Rule 14
  // refuse now). Selects the admissible triangles again and forgets the
  // optimum only when the set changes; it holds across set_kept.
  void set_excluded(std::vector<EdgeKey> excluded);
  const std::vector<EdgeKey>& excluded() const { return excluded_; }

  // Rule 14's question: does some optimal completion contain the triangle p x y?
  // False when p x y is not admissible (degenerate, a third triangle at px or
  // py, intersecting a kept triangle, or already kept).
  bool in_optimal_triangulation(std::size_t x, std::size_t y) const;
  bool in_optimal_triangulation_exhaustive(std::size_t x, std::size_t y) const;

  // The same question when a completion may use only the triangles p a b that
  // `admits(a, b)` accepts (reading def5_completion = admitted_triangles; p x
  // y itself counts as admitted). The indexed form asks `admits` only about
  // the triangles of the completions its searches find and leaves out those
  // it refuses until the answer holds with them left out; the exhaustive
  // form asks about every admissible triangle first. Same answer. The
  // triangles left out are excluded() afterwards.
  using TriangleAdmits = std::function<bool(std::size_t, std::size_t)>;
  bool in_optimal_admitted_triangulation(std::size_t x, std::size_t y, const TriangleAdmits& admits);
  bool in_optimal_admitted_triangulation_exhaustive(std::size_t x, std::size_t y, const TriangleAdmits& admits);

  // Every admissible triangle p x y (as x < y) that some optimal completion
  // contains: one Rule 14 question per triangle, or two exhaustive passes.
  std::vector<EdgeKey> optimal_triangles() const;
  std::vector<EdgeKey> optimal_triangles_exhaustive() const;

  // The angles of an optimal completion (its value), by each search.
  std::vector<const ExactAngle*> optimum() const;
  std::vector<const ExactAngle*> optimum_exhaustive() const;

  // Search nodes visited by the last call (cost).
  std::size_t nodes_visited() const { return nodes_; }

 private:
  friend struct Def5Search;
  int local(std::size_t x) const;  // index in neighbours_, -1 if absent
  void select_admissible();        // admissible_ from fitting_ and excluded_
  bool compatible(int pair1, int pair2) const;  // indices into admissible_
  const ExactAngle& weight(int v, int a, int b) const;  // dihedral at p x_v between p x_v x_a, p x_v x_b

  const EnclosedPoints& points_;
  std::size_t p_;
  std::vector<std::size_t> neighbours_;
  const TriangleIntersection& test_;
  std::vector<std::pair<int, int>> kept_;          // local pairs
  std::vector<EdgeKey> excluded_;                  // sorted (set_excluded)
  // Local pairs (i < j), lexicographic: the triangles that fit the kept set
  // (non-degenerate, not kept, at most two at an edge, no intersection with a
  // kept one), and of these the admissible ones, not excluded.
  std::vector<std::pair<int, int>> fitting_;
  std::vector<std::pair<int, int>> admissible_;
  std::vector<std::vector<int>> admissible_at_;    // per local vertex: positions in admissible_
  // Memos keyed by point indices (they survive set_neighbours), in 32 bits
  // (checked by the constructor); the hash is noexcept, so the tables do not
  // store it beside each entry. Only looked up, never iterated.
  template <std::size_t K>
  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, K>& k) const noexcept {
      std::size_t h = 0;
      for (std::uint32_t x : k) h = h * 1000003u ^ x;
      return h;
    }
  };
  mutable std::unordered_map<std::array<std::uint32_t, 4>, bool, KeyHash<4>> compatible_memo_;  // (x1, y1, x2, y2)
  mutable std::unordered_map<std::array<std::uint32_t, 3>, ExactAngle, KeyHash<3>> weights_;      // (x, y, z), y < z
  mutable std::size_t nodes_ = 0;
  // The optimum of the current kept set, computed on first use.
  mutable bool optimum_known_ = false;
  mutable std::vector<const ExactAngle*> optimum_;
  mutable double optimum_lo_ = 0, optimum_hi_ = 0;
  void ensure_optimum() const;
  mutable std::vector<int> optimum_chosen_;  // the triangles (admissible positions) of optimum_
  // The triangles of a completion with p x y that reaches the optimum, if any.
  std::optional<std::vector<int>> reaching_completion(std::size_t x, std::size_t y) const;
};

}  // namespace sdg
