// Definition 5's triangulation around each point for Step 7's Rule 14 ("p
// fulfills Rule 14"): one TriangulationAroundPoint per point, built on first
// use from the current G (N(p)) and the faces of FT at p, kept while they
// stay the same and brought up to date when they change (docs/spec/def5.md,
// docs/spec/step7.md). Internal to Step 7.
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/defs/def5_optimal_triangulation.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

namespace sdg::step7 {

class FanCache final : public FansAroundPoints {
 public:
  // graph and faces are read at each call: they are Step 7's G and FT as they grow.
  FanCache(const EnclosedPoints& points, const Sdg& graph, const FaceSet& faces,
           const TriangleIntersection& intersection)
      : points_(points), graph_(graph), faces_(faces), intersection_(intersection), fans_(points.size()),
        fan_faces_(points.size(), std::size_t(-1)) {}

  // The fan at p, with N(p) from the graph (unless neighbours_from_graph is
  // false: then its neighbours stay as last set) and the faces at p kept.
  TriangulationAroundPoint& fan(std::size_t p, bool neighbours_from_graph = true);
  TriangulationAroundPoint& around(std::size_t p) override { return fan(p); }

  // fan(x), its neighbours completed by y when the closing edge xy is not yet
  // in the graph (Rule 14 at a corner of the triangle other than the pair's
  // point, reading rule14_scope = all_corners). The next fan(x) sees the
  // changed neighbour count and resets the cache.
  TriangulationAroundPoint& fan_with(std::size_t x, std::size_t y);
  TriangulationAroundPoint& around_with(std::size_t x, std::size_t y) override { return fan_with(x, y); }

  // Reading def5_completion = admitted_triangles: the completions at p use
  // only the triangles p x y that `admits` accepts (Step 7's rules before
  // Rule 14, asked by Rule 14 at each question: no verdict is cached).
  void set_admits(std::function<bool(std::size_t p, std::size_t x, std::size_t y)> admits) {
    admits_ = std::move(admits);
  }
  const std::function<bool(std::size_t, std::size_t, std::size_t)>& admits() const override { return admits_; }

  // The triangles the fan at x left out when it was last used (none when it
  // was never built or has been released).
  std::vector<EdgeKey> excluded_at(std::size_t x) const { return fans_[x] ? fans_[x]->excluded() : std::vector<EdgeKey>{}; }

  // Forget the fan at x (its faces changed other than by insertion).
  void reset(std::size_t x) { fans_[x].reset(); }

  // Once every edge at x has two faces, Rule 9 refuses every further triangle
  // at x (each has two edges at x), so x gets no new face or edge and Rule 14,
  // after Rule 9, is never asked about x again: free the fan's memos
  // (docs/spec/def5.md, memory).
  void release_closed_fan(std::size_t x);

 private:
  const EnclosedPoints& points_;
  const Sdg& graph_;
  const FaceSet& faces_;
  const TriangleIntersection& intersection_;
  std::vector<std::unique_ptr<TriangulationAroundPoint>> fans_;
  std::vector<std::size_t> fan_faces_;  // faces at p when fans_[p] was last given its kept set
  std::function<bool(std::size_t, std::size_t, std::size_t)> admits_;
};

}  // namespace sdg::step7
