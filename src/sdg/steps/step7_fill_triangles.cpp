// Step 7's main loop: queue every edge pair of G, take them in the order of
// the sorted list, insert the triangles the rules accept (docs/spec/step7.md).
// The rules and the trace lines are bound in step7_rule_binding.cpp, the
// closing pass is step7_close_holes.cpp.
#include "sdg/steps/step7_fill_triangles.hpp"

#include "sdg/steps/parallel.hpp"
#include "sdg/steps/step7_filler.hpp"

#include <algorithm>
#include <utility>

namespace sdg {
namespace step7 {

Filler::Filler(const Context& context, Sdg graph, Trace& trace)
    : context_(context),
      points_(context.enclosed()),
      trace_(trace),
      graph_(std::move(graph)),
      faces_(points_.size()),
      rule03_(context.params),
      intersection_(points_),
      overlay_index_(context, graph_),
      kd_(context.point_index()),
      fans_(points_, graph_, faces_, intersection_),
      refused14_(points_.size()),
      keys_(points_),
      queue_(LaterPair{&keys_}),
      revisit_(context.readings.is("step7_pair_revisit", "until_no_insertion")) {
  // A closed surface of n points has 3n - 6 edges and 2n - 4 faces: room for
  // them at once, so the edge -> faces table never doubles while it is large.
  faces_.reserve(3 * points_.size(), 2 * points_.size());
  bind_rules();
}

Step7Result Filler::run(const std::function<void(double)>& progress) {
  queue_first_pairs();
  Step7Result result{Sdg{}, {}, 0, {}};
  auto drain = [&] {
    while (!queue_.empty()) {
      const EdgePair pair = queue_.top();
      queue_.pop();
      ++result.pairs_considered;
      consider(pair, result.pairs_considered);
      if (progress && result.pairs_considered % 1000 == 0)
        progress(double(result.pairs_considered) / double(pairs_queued_));
    }
  };
  drain();
  while (revisit_ && !refused_.empty()) {  // reading step7_pair_revisit = until_no_insertion
    const std::size_t faces_before = faces_.size();
    std::vector<EdgePair> again;
    again.swap(refused_);
    for (const EdgePair& e : again)
      if (!faces_.contains(canonical_face(e.p, e.a, e.b))) push_again(e.p, e.a, e.b);
    drain();
    if (faces_.size() == faces_before) break;
  }
  queue_.release();
  if (context_.readings.is("close_holes", "on")) close_holes();
  result.graph = std::move(graph_);
  result.faces = std::move(faces_).take_faces();
  result.verdicts = verdicts();
  return result;
}

// Every edge pair of G at every point, as push() would queue them point by
// point (the same numbers): each point's pairs and their key enclosures are
// computed on their own (in parallel), the heap is built once. The order in
// which the queue gives the pairs is the same, as LaterPair is a strict total
// order on distinct pairs.
void Filler::queue_first_pairs() {
  const std::size_t n = points_.size();
  std::vector<std::size_t> first(n + 1, 0);  // the number of p's first pair
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t d = graph_.degree(p);
    first[p + 1] = first[p] + d * (d - std::min<std::size_t>(d, 1)) / 2;
  }
  const std::uint32_t id0 = keys_.add(first[n]);
  queue_.fill(first[n]);
  for_each_index(context_.threads, n, [&](std::size_t p) {
    const std::vector<std::size_t> nb = graph_.neighbours(p);
    std::size_t k = first[p];
    for (std::size_t i = 0; i < nb.size(); ++i)
      for (std::size_t j = i + 1; j < nb.size(); ++j, ++k)
        queue_.slot(k) = make_pair_at(points_, std::uint32_t(id0 + k), p, nb[i], nb[j]);
  });
  pairs_queued_ = first[n];
  queue_.heapify();
}

// A pair enters the queue once when it is new (the start, or a new edge of
// G made it: the main loop never removes an edge, so a pair with a new edge
// was never queued before), and again only after it was considered
// (push_again).
void Filler::push(std::size_t p, std::size_t a, std::size_t b) {
  ++pairs_queued_;
  push_again(p, a, b);
}

void Filler::push_again(std::size_t p, std::size_t a, std::size_t b) {
  queue_.push(make_pair_at(points_, keys_, p, a, b));
}

void Filler::consider(const EdgePair& e, std::size_t rank) {
  const Face t = canonical_face(e.p, e.a, e.b);
  if (faces_.contains(t)) {
    ++face_exists_;
    record(e, rank, "face_exists", nullptr, "the triangle was inserted through another edge pair");
    return;
  }
  const auto [failed, verdict] = first_failure(rules_, TriangleCandidate{graph_, faces_, e.p, e.a, e.b, t});
  if (failed) {
    ++refusals_[std::size_t(failed - rules_.data())];
    if (failed->name == "rule14") refused14_[e.p].push_back({e.a, e.b});
    if (revisit_) refused_.push_back(e);
    record(e, rank, failed->name, &verdict, "");
    return;
  }
  ++accepted_;
  record(e, rank, "operation4", nullptr, "", true);
  insert(e, t);
}

void Filler::insert(const EdgePair& e, const Face& t) {
  const std::size_t id = faces_.add(t);
  face_boxes_.insert(id, triangle_box(points_, t));
  // A Rule 14 refusal depended on the faces kept at its point: reconsider it
  // now that x has one more (docs/spec/rule14.md).
  for (std::size_t x : t) {
    std::vector<std::pair<std::size_t, std::size_t>> again;
    again.swap(refused14_[x]);
    for (const auto& [a, b] : again) push_again(x, a, b);
  }
  if (graph_.add_edge(e.a, e.b, 7)) {
    overlay_index_.edge_added(edge_key(e.a, e.b));
    for (const auto& [x, y] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}})
      for (std::size_t z : graph_.neighbours(x))
        if (z != y) push(x, y, z);
  }
  for (std::size_t x : t) fans_.release_closed_fan(x);
}

}  // namespace step7

Step7Result step7_fill_triangles(const Context& context, Sdg graph, Trace& trace,
                                 const std::function<void(double)>& progress) {
  return step7::Filler(context, std::move(graph), trace).run(progress);
}

}  // namespace sdg
