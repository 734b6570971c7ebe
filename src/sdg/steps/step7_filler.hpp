// Step 7's state and its parts (Mencl & Müller, Operations 2–4; the contract
// is in step7_fill_triangles.hpp and docs/spec/step7.md). One Filler runs
// Step 7 once; its member functions live by job in
// - step7_fill_triangles.cpp: the main loop (queue the edge pairs, consider
//   each, insert the accepted triangles, reconsider Rule 14's refusals);
// - step7_rule_binding.cpp: Step 7's rules from the registry, built from the
//   step's graph, faces and indices, and the trace line of each decision;
// - step7_close_holes.cpp: the closing pass (reading close_holes = on,
//   beyond the paper);
// - step7_join_fragments.cpp: its joins of fragments and unused points.
// Internal to Step 7.
#pragma once

#include "sdg/core/face_set.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/spatial/edge_box_tree.hpp"
#include "sdg/spatial/face_box_tree.hpp"
#include "sdg/spatial/point_kd_tree.hpp"
#include "sdg/steps/step7_edge_pairs.hpp"
#include "sdg/steps/step7_fan_cache.hpp"
#include "sdg/steps/step7_fill_triangles.hpp"

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sdg::step7 {

// Which edge pairs a fill of the closing pass takes: only pairs within
// `within` (when given); pairs with the point `first` before all others.
struct FillScope {
  const std::set<std::size_t>* within = nullptr;
  std::optional<std::size_t> first;
};

class Filler {
 public:
  Filler(const Context& context, Sdg graph, Trace& trace);
  Filler(const Filler&) = delete;  // the bound rules point into this object
  Filler& operator=(const Filler&) = delete;

  Step7Result run(const std::function<void(double)>& progress);

 private:
  // --- the main loop (step7_fill_triangles.cpp)
  void queue_first_pairs();
  void push(std::size_t p, std::size_t a, std::size_t b);
  void push_again(std::size_t p, std::size_t a, std::size_t b);
  // rank: the pair's position in the order of the queue (1 = taken first).
  void consider(const EdgePair& e, std::size_t rank);
  void insert(const EdgePair& e, const Face& t);

  // --- the rules and the trace (step7_rule_binding.cpp)
  void bind_rules();
  // Do the step's rules before Rule 14 accept the triangle of the pair
  // (p; x, y) now? (reading def5_completion = admitted_triangles)
  bool admitted_before_rule14(std::size_t p, std::size_t x, std::size_t y) const;
  // The trace line of a decision, built only when the trace is on.
  void record(const EdgePair& e, std::size_t rank, const std::string& rule, const Verdict* refusal, const char* note,
              bool accepted = false);
  // The verdict counts of the report: "accepted", "face_exists" and each refusing rule.
  std::map<std::string, std::size_t> verdicts() const;

  // --- the closing pass (step7_close_holes.cpp)
  // A boundary loop: its edges (one triangle each) in order around the hole,
  // and its points with the points in no face that have an edge to one of them.
  struct BoundaryLoop {
    std::vector<EdgeKey> edges;
    std::vector<std::size_t> points;  // sorted
  };
  void bind_closing_attempts();
  void close_holes();
  void rebuild_faces(const std::vector<Face>& faces);
  std::vector<std::vector<std::size_t>> fans_at(std::size_t x) const;
  bool fan_is_closed(std::size_t x, const std::vector<std::size_t>& fan) const;
  std::vector<std::vector<std::size_t>> extra_fans(std::size_t x) const;
  std::vector<Face> faces_to_take_out() const;
  void take_out_faces(const std::vector<Face>& out, const char* why);
  void take_out_extra_fans();
  bool take_out_one_extra_fan(std::size_t x, bool even_if_unused);
  std::vector<BoundaryLoop> boundary_loops() const;
  std::vector<std::size_t> open_neighbours(std::size_t x) const;
  std::size_t fan_count(std::size_t x) const;
  bool close_loop(const BoundaryLoop& loop);
  bool close_widened(const BoundaryLoop& loop);
  bool refill_band(const std::set<std::size_t>& rim, const std::vector<EdgeKey>& watched_seed,
                   std::set<std::size_t> region, const char* why, std::size_t freed_from_step,
                   std::optional<std::size_t> first = {});
  bool fill_by_attempts(const std::vector<std::size_t>& points,
                        const std::function<bool(const std::vector<EdgeKey>&)>& test, const FillScope& scope = {});
  bool has_open_edge(const std::vector<EdgeKey>& edges) const;
  bool fans_hold(const std::map<std::size_t, std::size_t>& fans_before, bool keep_every_face) const;
  void add_face(const Face& f);
  void restore_edges(const std::vector<std::pair<EdgeKey, EdgeInfo>>& edges);
  Verdict closing_edge_rule03(std::size_t a, std::size_t b);
  // Fills from the edge pairs at `points` (in `scope`) by the current
  // attempt's rules; kept when closed_test holds.
  bool close_component(std::vector<std::size_t> points,
                       const std::function<bool(const std::vector<EdgeKey>&)>& closed_test, const FillScope& scope);
  // The trace line of a face the pass takes out (or puts back).
  void record_taken_out(const Face& f, const char* why, bool put_back = false);
  void record_taken_out_chord(const EdgeKey& e);

  // --- the closing pass's joins (step7_join_fragments.cpp)
  std::vector<std::vector<std::size_t>> pieces() const;
  std::vector<std::size_t> objects() const;
  std::optional<std::vector<Face>> next_fragment(const std::set<std::vector<Face>>& tried) const;
  void join_fragments();
  bool join(const std::vector<Face>& fragment, const std::set<std::size_t>& own, bool one_piece_less);
  bool join_widened(std::size_t x);

  const Context& context_;
  const EnclosedPoints& points_;
  Trace& trace_;
  Sdg graph_;
  FaceSet faces_;
  Rule03 rule03_;  // the closing pass's new edges (close_holes)
  TriangleIntersection intersection_;
  Rule01Index overlay_index_;  // Rule 1's index over graph_; told of each edge the main loop adds
  const PointKdTree* kd_;  // the context's kd-tree of the points, null in the brute form
  FaceBoxTree face_boxes_;
  FanCache fans_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> refused14_;  // per point: (a, b) refused by Rule 14
  ExactKeys keys_;
  EdgePairQueue queue_;
  StepRules<TriangleCandidate> rules_;
  std::vector<StepRules<TriangleCandidate>> closing_attempts_;  // rules_ with bounds lifted (close_holes)
  const StepRules<TriangleCandidate>* closing_rules_ = nullptr;  // the current attempt's
  std::vector<std::string> closing_notes_;  // per attempt: the rules it lifts and those that hold, in words
  std::string closing_note_;                // the current attempt's
  std::size_t closed_components_ = 0;
  const bool revisit_;  // reading step7_pair_revisit = until_no_insertion
  std::vector<EdgePair> refused_;  // the pairs refused since the last round (revisit_)
  std::vector<std::size_t> refusals_;  // per position in rules_
  std::size_t accepted_ = 0, face_exists_ = 0;
  std::size_t pairs_queued_ = 0;  // the pairs queued as new (the progress's denominator)
};

}  // namespace sdg::step7
