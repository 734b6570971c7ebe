#include "sdg/steps/step7_fill_triangles.hpp"

#include "sdg/core/face_set.hpp"
#include "sdg/defs/def5_optimal_triangulation.hpp"
#include "sdg/exact/interval.hpp"
#include "sdg/graph/trace_numbers.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"
#include "sdg/rules/rule09_triangle_incidence.hpp"
#include "sdg/rules/rule10_triangle_intersection.hpp"
#include "sdg/rules/rule11_overlaying_faces.hpp"
#include "sdg/rules/rule12_face_pair_angle.hpp"
#include "sdg/rules/rule13_edge_pair_angle.hpp"
#include "sdg/rules/rule14_smoothness.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/spatial/face_box_tree.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <map>
#include <queue>
#include <set>
#include <tuple>

namespace sdg {
namespace {

// An edge pair at p, ordered by its key sign(d)·d²/N (larger key = smaller
// angle). The queue compares certified interval enclosures of the keys and
// computes the exact rational key (once per pair, kept in ExactKeys) only when
// they overlap: the order is the exact one (docs/spec/step7.md).
struct EdgePair {
  Interval key;
  std::size_t id;  // index into ExactKeys
  std::size_t p, a, b;
};

class ExactKeys {
 public:
  explicit ExactKeys(const std::vector<Point3>& points) : points_(points) {}
  std::size_t add() {
    keys_.emplace_back();
    return keys_.size() - 1;
  }
  const Rational& key(const EdgePair& e) const {
    auto& k = keys_[e.id];
    if (!k) {
      const Vector3 u = points_[e.a] - points_[e.p], v = points_[e.b] - points_[e.p];
      const Rational d = dot(u, v);
      k = std::make_unique<Rational>(d * d / (squared_length(u) * squared_length(v)));
      if (sgn(d) < 0) *k = -*k;
    }
    return *k;
  }

 private:
  const std::vector<Point3>& points_;
  mutable std::deque<std::unique_ptr<Rational>> keys_;
};

// The priority queue's "less": lower priority = larger angle, then larger (p, a, b).
struct LaterPair {
  const ExactKeys* keys;
  bool operator()(const EdgePair& x, const EdgePair& y) const {
    int c;
    if (x.key.sup() < y.key.inf()) c = -1;
    else if (x.key.inf() > y.key.sup()) c = 1;
    else c = cmp(keys->key(x), keys->key(y));
    if (c != 0) return c < 0;
    return std::tie(x.p, x.a, x.b) > std::tie(y.p, y.a, y.b);
  }
};

EdgePair make_pair_at(const std::vector<Point3>& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b) {
  if (a > b) std::swap(a, b);
  const FastIntervalVector3 ip = unprotected_interval_of(points[p]), ia = unprotected_interval_of(points[a]),
                            ib = unprotected_interval_of(points[b]);
  const FastInterval::Protector upward;
  const FastIntervalVector3 u = ia - ip, v = ib - ip;
  const FastInterval d = dot(u, v);
  return {protected_interval(d * CGAL::abs(d) / (dot(u, u) * dot(v, v))), keys.add(), p, a, b};
}

// The edge pairs (a, b), a < b, pushed at each point p: a flat list per point
// (a point has a few dozen pairs), used as a set.
class PushedPairs {
 public:
  explicit PushedPairs(std::size_t vertex_count) : at_(vertex_count) {}
  bool insert(std::size_t p, std::size_t a, std::size_t b) {
    auto& here = at_[p];
    if (std::find(here.begin(), here.end(), EdgeKey{a, b}) != here.end()) return false;
    here.push_back({a, b});
    ++size_;
    return true;
  }
  void erase(std::size_t p, std::size_t a, std::size_t b) {
    auto& here = at_[p];
    const auto it = std::find(here.begin(), here.end(), EdgeKey{a, b});
    if (it == here.end()) return;
    *it = here.back();
    here.pop_back();
    --size_;
  }
  std::size_t size() const { return size_; }

 private:
  std::vector<std::vector<EdgeKey>> at_;
  std::size_t size_ = 0;
};

class Filler {
 public:
  Filler(const Context& context, const Sdg& graph, Trace& trace)
      : context_(context),
        points_(context.points.points),
        trace_(trace),
        graph_(graph),
        faces_(points_.size()),
        rule01_(context.params),
        rule02_(context.params, context.readings),
        rule03_(context.params),
        rule11_(context.params),
        rule02_induced_(context.readings.is("rule02_in_step7", "induced_triangle")),
        rule13_border_pairs_(context.readings.is("rule13_scope", "border_pairs")),
        rule14_all_corners_(context.readings.is("rule14_scope", "all_corners")),
        facepair_(context.params.facepair_anglemin),
        edgepair_(context.params.edgepair_anglemax),
        intersection_(points_),
        pushed_(points_.size()),
        fans_(points_.size()),
        refused14_(points_.size()),
        fan_faces_(points_.size(), std::size_t(-1)),
        keys_(points_),
        queue_(LaterPair{&keys_}) {
    if (!context.brute) {
      edge_boxes_.emplace(rule01_index(points_, graph_, rule01_));
      kd_.emplace(points_);
    }
    bind_rules();
  }
  Filler(const Filler&) = delete;  // the bound rules point into this object
  Filler& operator=(const Filler&) = delete;

  Step7Result run(const std::function<void(double)>& progress) {
    for (std::size_t p = 0; p < points_.size(); ++p) {
      const std::vector<std::size_t> n = graph_.neighbours(p);
      for (std::size_t i = 0; i < n.size(); ++i)
        for (std::size_t j = i + 1; j < n.size(); ++j) push(p, n[i], n[j]);
    }
    Step7Result result{Sdg{}, {}, 0, {}};
    auto drain = [&] {
      while (!queue_.empty()) {
        const EdgePair pair = queue_.top();
        queue_.pop();
        ++result.pairs_considered;
        consider(pair, result.pairs_considered);
        if (progress && result.pairs_considered % 1000 == 0)
          progress(double(result.pairs_considered) / double(pushed_.size()));
      }
    };
    drain();
    while (revisit_ && !refused_.empty()) {  // reading step7_pair_revisit = until_no_insertion
      const std::size_t faces_before = faces_.size();
      std::vector<EdgePair> again;
      again.swap(refused_);
      for (const EdgePair& e : again)
        if (!faces_.contains(canonical_face(e.p, e.a, e.b))) {
          pushed_.erase(e.p, std::min(e.a, e.b), std::max(e.a, e.b));
          push(e.p, e.a, e.b);
        }
      drain();
      if (faces_.size() == faces_before) break;
    }
    if (context_.readings.is("close_holes", "on")) close_holes();
    result.graph = std::move(graph_);
    result.faces = faces_.faces();
    result.verdicts = verdicts();
    return result;
  }

 private:
  void push(std::size_t p, std::size_t a, std::size_t b) {
    if (a > b) std::swap(a, b);
    if (!pushed_.insert(p, a, b)) return;
    queue_.push(make_pair_at(points_, keys_, p, a, b));
  }

  TriangulationAroundPoint& fan(std::size_t p, bool neighbours_from_graph = true) {
    auto& f = fans_[p];
    if (!f) {
      f = std::make_unique<TriangulationAroundPoint>(points_, p, graph_.neighbours(p), intersection_);
      fan_faces_[p] = std::size_t(-1);
    } else if (neighbours_from_graph && f->neighbours().size() != graph_.degree(p)) {
      f->set_neighbours(graph_.neighbours(p));
      fan_faces_[p] = std::size_t(-1);
    }
    if (fan_faces_[p] != faces_.at_vertex(p).size()) {
      std::vector<EdgeKey> kept;
      for (std::size_t id : faces_.at_vertex(p)) {
        const Face& t = faces_.faces()[id];
        std::size_t others[2], k = 0;
        for (std::size_t v : t)
          if (v != p) others[k++] = v;
        kept.push_back({others[0], others[1]});
      }
      f->set_kept(kept);
      fan_faces_[p] = faces_.at_vertex(p).size();
    }
    return *f;
  }

  // fan(x), its neighbours completed by y when the closing edge xy is not yet
  // in the graph (Rule 14 at a corner of the triangle other than the pair's
  // point, reading rule14_scope = all_corners). The next fan(x) sees the
  // changed neighbour count and resets the cache.
  TriangulationAroundPoint& fan_with(std::size_t x, std::size_t y) {
    TriangulationAroundPoint& f = fan(x);
    if (graph_.has_edge(x, y)) return f;
    std::vector<std::size_t> n = graph_.neighbours(x);
    n.insert(std::upper_bound(n.begin(), n.end(), y), y);
    f.set_neighbours(n);
    fan_faces_[x] = std::size_t(-1);
    return fan(x, false);
  }

  // The rules of Step 7 from the registry, cheapest first (rules_of_step(7)):
  // 13, degenerate, 9, 12, 1, 2, 11, 10, 14; Rules 1 and 2 and the user-defined
  // edge rules judge the closing edge ab, and only when it is not yet in G
  // (pa, pb are); then the user-defined triangle rules.
  void bind_rules() {
    auto closing_is_old = [this](const TriangleCandidate& t) { return graph_.has_edge(t.a, t.b); };
    rules_ = bind_step_rules<TriangleCandidate>(
        context_.rules, 7,
        {{"rule13",
          {"rule13",
           [this](const TriangleCandidate& t) {
             // Reading rule13_scope = border_pairs: only a pair of border edges (one triangle each) is judged.
             if (rule13_border_pairs_ && (faces_.at_edge(t.p, t.a).size() != 1 || faces_.at_edge(t.p, t.b).size() != 1))
               return Verdict::accept();
             return rule13_edge_pair_angle(points_, t.p, t.a, t.b, edgepair_);
           }}},
         {"degenerate",
          {"degenerate",
           [this](const TriangleCandidate& t) {
             return collinear(points_[t.p], points_[t.a], points_[t.b]) ? Verdict::reject() : Verdict::accept();
           }}},
         {"rule09", {"rule09", [this](const TriangleCandidate& t) { return rule09_triangle_incidence(faces_, t.face); }}},
         {"rule12",
          {"rule12",
           [this](const TriangleCandidate& t) { return rule12_face_pair_angle(points_, faces_, t.face, facepair_); }}},
         {"rule01",
          {"rule01",
           [this, closing_is_old](const TriangleCandidate& t) {
             if (closing_is_old(t)) return Verdict::accept();
             return rule01_overlaying_edges(context_, graph_, edge_key(t.a, t.b), rule01_,
                                            edge_boxes_ ? &*edge_boxes_ : nullptr);
           }}},
         {"rule02",
          {"rule02",
           [this, closing_is_old](const TriangleCandidate& t) {
             if (rule02_induced_) return rule02_induced_triangle(points_, t.p, t.a, t.b, rule02_);
             if (closing_is_old(t)) return Verdict::accept();
             return rule02_in_reading(context_, graph_, edge_key(t.a, t.b), rule02_, kd_ ? &*kd_ : nullptr);
           }}},
         {"rule11",
          {"rule11",
           [this](const TriangleCandidate& t) {
             return kd_ ? rule11_overlaying_faces_indexed(points_, t.face, rule11_, *kd_)
                        : rule11_overlaying_faces_brute(points_, t.face, rule11_);
           }}},
         {"rule10",
          {"rule10",
           [this](const TriangleCandidate& t) {
             return kd_ ? rule10_triangle_intersection_indexed(points_, faces_, t.face, intersection_, face_boxes_)
                        : rule10_triangle_intersection_brute(faces_, t.face, intersection_);
           }}},
         {"rule14",
          {"rule14",
           [this](const TriangleCandidate& t) {
             Verdict v = rule14_smoothness(fan(t.p), t.a, t.b, context_.brute);
             if (!v.accepted || !rule14_all_corners_) return v;
             for (const auto& [corner, x, y] : {std::array{t.a, t.p, t.b}, std::array{t.b, t.p, t.a}}) {
               Verdict w = rule14_smoothness(fan_with(corner, y), x, y, context_.brute);
               if (!w.accepted) return w;
             }
             return v;
           }}}});
    for (const UserRule<EdgeRule>& u : context_.rules.edge_rules()) {
      if (!context_.rules.enabled(u.name) || std::find(u.steps.begin(), u.steps.end(), 7) == u.steps.end()) continue;
      const EdgeRule& f = u.rule;
      rules_.push_back({u.name, [this, closing_is_old, &f](const TriangleCandidate& t) {
                          if (closing_is_old(t)) return Verdict::accept();
                          return f(context_, EdgeCandidate{7, graph_, edge_key(t.a, t.b), std::nullopt});
                        }});
    }
    append_user_rules(context_.rules, context_, 7, context_.rules.triangle_rules(), rules_);
    refusals_.assign(rules_.size(), 0);
    // The closing pass's attempts: Rule 13 lifted; then Rule 2 as well; then Rule 12; then Rule 11.
    const std::vector<std::set<std::string>> lifted = {{"rule13"}, {"rule13", "rule02"}, {"rule13", "rule02", "rule12"}, {"rule13", "rule02", "rule12", "rule11"}};
    closing_lifted_ = {"Rule 13", "Rules 13 and 2", "Rules 13, 2 and 12", "Rules 13, 2, 12 and 11"};
    for (const auto& names : lifted) {
      closing_attempts_.emplace_back();
      for (const auto& r : rules_)
        if (!names.count(r.name)) closing_attempts_.back().push_back(r);
    }
  }

  // rank: the pair's position in the order of the queue (1 = taken first).
  void consider(const EdgePair& e, std::size_t rank) {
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

  // The trace line of a decision, built only when the trace is on.
  void record(const EdgePair& e, std::size_t rank, const std::string& rule, const Verdict* refusal, const char* note,
              bool accepted = false) {
    if (!trace_.enabled()) return;
    Decision d;
    d.step = 7;
    d.rule = rule;
    d.candidate = {e.p, e.a, e.b};
    d.accepted = accepted;
    d.note = note;
    d.values = {{"angle", approx_angle_degrees(points_[e.a] - points_[e.p], points_[e.b] - points_[e.p])},
                {"rank", double(rank)}};
    if (refusal) {
      d.witness_kind = refusal->witness_kind;
      d.witness = refusal->witness;
    }
    if (accepted) d.values.push_back({"face", double(faces_.faces().size())});
    trace_.record(std::move(d));
  }

  // The verdict counts of the report: "accepted", "face_exists" and each refusing rule.
  std::map<std::string, std::size_t> verdicts() const {
    std::map<std::string, std::size_t> out;
    if (accepted_) out["accepted"] = accepted_;
    if (face_exists_) out["face_exists"] = face_exists_;
    for (std::size_t k = 0; k < rules_.size(); ++k)
      if (refusals_[k]) out[rules_[k].name] += refusals_[k];
    return out;
  }

  void insert(const EdgePair& e, const Face& t) {
    const std::size_t id = faces_.add(t);
    face_boxes_.insert(id, triangle_box(points_, t));
    // A Rule 14 refusal depended on the faces kept at its point: reconsider it
    // now that x has one more (docs/spec/rule14.md).
    for (std::size_t x : t) {
      std::vector<std::pair<std::size_t, std::size_t>> again;
      again.swap(refused14_[x]);
      for (const auto& [a, b] : again) {
        pushed_.erase(x, a, b);
        push(x, a, b);
      }
    }
    if (graph_.add_edge(e.a, e.b, 7)) {
      if (edge_boxes_) edge_boxes_->insert(edge_key(e.a, e.b), rule01_reach_box(points_, edge_key(e.a, e.b), rule01_));
      for (const auto& [x, y] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}})
        for (std::size_t z : graph_.neighbours(x))
          if (z != y) push(x, y, z);
    }
    for (std::size_t x : t) release_closed_fan(x);
  }

  // --- Extension beyond the paper: closing the holes (reading close_holes = on,
  // docs/spec/readings.md#close_holes). Each boundary loop (traced within
  // fans, with the points in no face that have an edge to it) is filled by the
  // same edge-pair procedure restricted to its points: first with Rule 13
  // lifted, then Rules 13 and 2, then 13, 2 and 12, then 13, 2, 12 and 11
  // (a point of the opposite wall of a thin part above the gap), with Rule 3 on every
  // new edge; a fill is kept when it closes the loop (no edge of it or of the
  // fill with one triangle left, no point with more fans than before), and
  // undone otherwise.
  //
  // Before filling, the pass takes out what keeps a loop from closing: at a
  // point with several fans, every fan but one (the largest closed fan, else
  // the largest fan; ties: the fan with the earliest face), and every piece of
  // at most two faces. At a loop that does not close, the faces taken out at
  // its points are put back where a corner would otherwise be left with no
  // face; the other ones (extra fans, flaps) stay out.
  void close_holes() {
    std::vector<Face> removed = faces_to_take_out();
    if (!removed.empty()) {
      std::set<Face> out(removed.begin(), removed.end());
      std::vector<Face> kept;
      for (const Face& f : faces_.faces())
        if (!out.count(f)) kept.push_back(f);
      rebuild_faces(kept);
      for (const Face& f : removed)
        for (std::size_t v : f) fans_[v].reset();
    }
    for (const BoundaryLoop& loop : boundary_loops()) {
      if (close_loop(loop)) continue;
      // put back the faces taken out at its points that a point needs (one of
      // its corners has no face left); the others (extra fans, flaps) stay out
      const std::set<std::size_t> members(loop.points.begin(), loop.points.end());
      for (const Face& f : removed)
        if (members.count(f[0]) || members.count(f[1]) || members.count(f[2])) {
          if (faces_.contains(f)) continue;
          if (std::all_of(f.begin(), f.end(), [&](std::size_t v) { return !faces_.at_vertex(v).empty(); })) continue;
          faces_.add(f);
          face_boxes_.insert(faces_.size() - 1, triangle_box(points_, f));
          for (std::size_t v : f) fans_[v].reset();
        }
    }
  }


  void rebuild_faces(const std::vector<Face>& faces) {
    faces_ = FaceSet(points_.size());
    face_boxes_ = FaceBoxTree();
    for (const Face& f : faces) {
      faces_.add(f);
      face_boxes_.insert(faces_.size() - 1, triangle_box(points_, f));
    }
  }

  // The fans at x: groups of face ids joined through the edges at x, each
  // sorted, in order of their first face.
  std::vector<std::vector<std::size_t>> fans_at(std::size_t x) const {
    const auto& ids = faces_.at_vertex(x);
    std::vector<std::size_t> parent(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k) parent[k] = k;
    auto find = [&](std::size_t k) {
      while (parent[k] != k) k = parent[k] = parent[parent[k]];
      return k;
    };
    std::map<std::size_t, std::size_t> first_at;
    for (std::size_t k = 0; k < ids.size(); ++k)
      for (std::size_t v : faces_.faces()[ids[k]]) {
        if (v == x) continue;
        const auto [it, fresh] = first_at.emplace(v, k);
        if (!fresh) parent[find(k)] = find(it->second);
      }
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t k = 0; k < ids.size(); ++k) groups[find(k)].push_back(ids[k]);
    std::vector<std::vector<std::size_t>> out;
    for (auto& [root, members] : groups) out.push_back(std::move(members));
    std::sort(out.begin(), out.end());
    return out;
  }

  bool fan_is_closed(std::size_t x, const std::vector<std::size_t>& fan) const {
    std::map<std::size_t, int> seen;
    for (std::size_t id : fan)
      for (std::size_t v : faces_.faces()[id])
        if (v != x) ++seen[v];
    return std::all_of(seen.begin(), seen.end(), [](const auto& kv) { return kv.second == 2; });
  }

  std::vector<Face> faces_to_take_out() const {
    std::set<std::size_t> out;
    for (std::size_t x = 0; x < points_.size(); ++x) {
      const auto fans = fans_at(x);
      if (fans.size() < 2) continue;
      std::size_t keep = 0;
      bool keep_closed = fan_is_closed(x, fans[0]);
      for (std::size_t k = 1; k < fans.size(); ++k) {
        const bool closed = fan_is_closed(x, fans[k]);
        if (std::make_pair(closed, fans[k].size()) > std::make_pair(keep_closed, fans[keep].size())) {
          keep = k;
          keep_closed = closed;
        }
      }
      for (std::size_t k = 0; k < fans.size(); ++k)
        if (k != keep) out.insert(fans[k].begin(), fans[k].end());
    }
    for (const std::vector<std::size_t>& piece : small_pieces(2)) out.insert(piece.begin(), piece.end());
    std::vector<Face> faces;
    for (std::size_t id : out) faces.push_back(faces_.faces()[id]);
    return faces;
  }

  // The pieces (faces joined through edges) of at most `limit` faces.
  std::vector<std::vector<std::size_t>> small_pieces(std::size_t limit) const {
    std::vector<std::vector<std::size_t>> out;
    std::vector<bool> seen(faces_.size(), false);
    for (std::size_t start = 0; start < faces_.size(); ++start) {
      if (seen[start]) continue;
      std::vector<std::size_t> piece{start}, stack{start};
      seen[start] = true;
      while (!stack.empty()) {
        const Face f = faces_.faces()[stack.back()];
        stack.pop_back();
        for (int k = 0; k < 3; ++k)
          for (std::size_t id : faces_.at_edge(f[k], f[(k + 1) % 3]))
            if (!seen[id]) {
              seen[id] = true;
              piece.push_back(id);
              stack.push_back(id);
            }
      }
      if (piece.size() <= limit) out.push_back(piece);
    }
    return out;
  }

  // A boundary loop: its edges (one triangle each) in order around the hole,
  // and its points with the points in no face that have an edge to one of them.
  struct BoundaryLoop {
    std::vector<EdgeKey> edges;
    std::vector<std::size_t> points;  // sorted
  };

  // The boundary loops, traced through fans: from an edge xy with one triangle,
  // at y the loop continues along the other edge with one triangle of the fan of
  // y that holds that triangle. In increasing size, ties by their smallest point.
  std::vector<BoundaryLoop> boundary_loops() const {
    std::vector<EdgeKey> boundary;
    for (const EdgeKey& e : graph_.edges())
      if (faces_.at_edge(e.first, e.second).size() == 1) boundary.push_back(e);
    std::set<EdgeKey> unvisited(boundary.begin(), boundary.end());
    std::vector<BoundaryLoop> loops;
    while (!unvisited.empty()) {
      BoundaryLoop loop;
      const EdgeKey start = *unvisited.begin();
      std::size_t x = start.first, y = start.second;
      for (;;) {
        const EdgeKey e = edge_key(x, y);
        if (!unvisited.erase(e)) break;
        loop.edges.push_back(e);
        const std::size_t face = faces_.at_edge(x, y).front();
        std::optional<std::size_t> next;
        for (const std::vector<std::size_t>& fan : fans_at(y)) {
          if (std::find(fan.begin(), fan.end(), face) == fan.end()) continue;
          for (std::size_t id : fan)
            for (std::size_t z : faces_.faces()[id])
              if (z != y && z != x && faces_.at_edge(y, z).size() == 1 && unvisited.count(edge_key(y, z))) next = z;
        }
        if (!next) break;
        x = y;
        y = *next;
      }
      std::set<std::size_t> points;
      for (const EdgeKey& e : loop.edges) points.insert({e.first, e.second});
      for (std::size_t v : std::vector<std::size_t>(points.begin(), points.end()))
        for (std::size_t w : graph_.neighbours(v))
          if (faces_.at_vertex(w).empty()) points.insert(w);
      loop.points.assign(points.begin(), points.end());
      loops.push_back(std::move(loop));
    }
    std::sort(loops.begin(), loops.end(), [](const BoundaryLoop& l, const BoundaryLoop& m) {
      return std::make_pair(l.edges.size(), l.points.front()) < std::make_pair(m.edges.size(), m.points.front());
    });
    return loops;
  }


  // Edges at x with fewer than two triangles.
  std::vector<std::size_t> open_neighbours(std::size_t x) const {
    std::vector<std::size_t> out;
    for (std::size_t y : graph_.neighbours(x))
      if (faces_.at_edge(x, y).size() < 2) out.push_back(y);
    return out;
  }

  // The number of fans of the faces at x (joined through the edges at x).
  std::size_t fan_count(std::size_t x) const { return fans_at(x).size(); }

  // Fills the loop; kept when none of its edges and of the new edges has one
  // triangle left, no point of it has more fans than before, and each point
  // of it that had no face has one closed fan.
  bool close_loop(const BoundaryLoop& loop) {
    std::map<std::size_t, std::size_t> fans_before;
    for (std::size_t x : loop.points) fans_before[x] = fan_count(x);
    for (std::size_t k = 0; k < closing_attempts_.size(); ++k) {
      closing_rules_ = &closing_attempts_[k];
      lifted_text_ = closing_lifted_[k];
      if (close_component(loop.points, [&](const std::vector<EdgeKey>& new_edges) {
      for (const auto& list : {loop.edges, new_edges})
        for (const EdgeKey& e : list)
          if (faces_.at_edge(e.first, e.second).size() == 1) return false;
      for (const auto& [x, before] : fans_before) {
        const std::size_t now = fan_count(x);
        if (now > std::max<std::size_t>(before, 1)) return false;
        if (before == 0 && now != 1) return false;
      }
      return true;
    }))
        return true;
    }
    return false;
  }

  // Rule 3's condition 1 on a new edge ab of the closing pass, in the graph
  // with ab: |ab| at most clustering_factormax times the average length of the
  // edges near each end. The pass adds only edges that Step 4 would keep: a
  // chord across a real hole is long against the edges around its ends, the
  // closing edge of a void of a random sample is not (docs/spec/readings.md).
  Verdict closing_edge_rule03(std::size_t a, std::size_t b) {
    const EdgeKey ab = edge_key(a, b);
    graph_.add_edge(a, b, 7);
    Verdict v = Verdict::accept();
    const PointKdTree* index = context_.brute || !kd_ ? nullptr : &*kd_;
    for (std::size_t p : {ab.first, ab.second})
      if (!rule03_length_holds_at(points_, graph_, p, ab, rule03_, index)) {
        v = Verdict::rejected_by_point(p);
        break;
      }
    graph_.remove_edge(a, b);
    return v;
  }

  bool close_component(std::vector<std::size_t> points,
                       const std::function<bool(const std::vector<EdgeKey>&)>& closed_test) {
    const std::size_t faces_before = faces_.size();
    std::vector<EdgeKey> new_edges;
    std::vector<Decision> decisions, refusals;
    std::priority_queue<EdgePair, std::vector<EdgePair>, LaterPair> queue(LaterPair{&keys_});
    std::set<std::array<std::size_t, 3>> pushed;
    auto push = [&](std::size_t p, std::size_t a, std::size_t b) {
      if (a > b) std::swap(a, b);
      if (pushed.insert({p, a, b}).second) queue.push(make_pair_at(points_, keys_, p, a, b));
    };
    for (std::size_t x : points) {
      const std::vector<std::size_t> open = open_neighbours(x);
      for (std::size_t i = 0; i < open.size(); ++i)
        for (std::size_t j = i + 1; j < open.size(); ++j) push(x, open[i], open[j]);
    }
    while (!queue.empty()) {
      const EdgePair e = queue.top();
      queue.pop();
      const Face t = canonical_face(e.p, e.a, e.b);
      if (faces_.contains(t)) continue;
      auto [failed, verdict] = first_failure(*closing_rules_, TriangleCandidate{graph_, faces_, e.p, e.a, e.b, t});
      std::string refusing = failed ? failed->name : "";
      if (!failed && !graph_.has_edge(e.a, e.b)) {
        verdict = closing_edge_rule03(e.a, e.b);
        if (!verdict.accepted) refusing = "rule03";
      }
      if (!refusing.empty()) {
        if (trace_.enabled()) {
          Decision d;
          d.step = 7;
          d.rule = refusing;
          d.candidate = {e.p, e.a, e.b};
          d.witness_kind = verdict.witness_kind;
          d.witness = verdict.witness;
          d.note = "closing pass refusal";
          refusals.push_back(std::move(d));
        }
        continue;
      }
      faces_.add(t);
      face_boxes_.insert(faces_.size() - 1, triangle_box(points_, t));
      if (graph_.add_edge(e.a, e.b, 7)) {
        new_edges.push_back(edge_key(e.a, e.b));
        if (edge_boxes_) edge_boxes_->insert(edge_key(e.a, e.b), rule01_reach_box(points_, edge_key(e.a, e.b), rule01_));
        for (const auto& [x, y] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}})
          for (std::size_t z : open_neighbours(x))
            if (z != y) push(x, y, z);
      }
      if (trace_.enabled()) {
        Decision d;
        d.step = 7;
        d.rule = "close_holes";
        d.candidate = {e.p, e.a, e.b};
        d.accepted = true;
        d.note = "closing pass (beyond the paper): " + lifted_text_ + " lifted, Rule 3 on its new edges, every other rule holds";
        decisions.push_back(std::move(d));
      }
    }
    for (const EdgeKey& k : new_edges) points.push_back(k.first), points.push_back(k.second);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    const bool closed = closed_test(new_edges);
    if (closed) {
      closed_components_++;
      for (Decision& d : decisions) trace_.record(std::move(d));
    } else {
      for (Decision& d : refusals) trace_.record(std::move(d));
      while (faces_.size() > faces_before) faces_.pop_back();
      for (const EdgeKey& k : new_edges) graph_.remove_edge(k.first, k.second);
    }
    for (std::size_t x : points) fans_[x].reset();
    if (trace_.enabled()) {
      Decision d;
      d.step = 7;
      d.rule = "close_holes";
      d.candidate = points;
      d.accepted = closed;
      d.note = closed ? "boundary component closed (" + std::to_string(faces_.size() - faces_before) + " faces)"
                      : "boundary component not closed by the pass: left as it was";
      trace_.record(std::move(d));
    }
    return closed;
  }

  // Definition 5's fan at x is a cache of its graph, faces and points, rebuilt
  // by fan(x) when asked again. Once every edge at x has two faces, Rule 9
  // refuses every further triangle at x (each has two edges at x), so x gets
  // no new face or edge and Rule 14, after Rule 9, is never asked about x
  // again: free the fan's memos (docs/spec/def5.md, memory).
  void release_closed_fan(std::size_t x) {
    if (!fans_[x] || faces_.at_vertex(x).size() < graph_.degree(x)) return;
    for (std::size_t y : graph_.neighbours(x))
      if (faces_.at_edge(x, y).size() < 2) return;
    fans_[x].reset();
  }

  const Context& context_;
  const std::vector<Point3>& points_;
  Trace& trace_;
  Sdg graph_;
  FaceSet faces_;
  Rule01 rule01_;
  Rule02 rule02_;
  Rule03 rule03_;  // the closing pass's new edges (close_holes)
  Rule11 rule11_;
  bool rule02_induced_, rule13_border_pairs_, rule14_all_corners_;  // readings (docs/spec/readings.md)
  AngleThreshold facepair_, edgepair_;
  TriangleIntersection intersection_;
  std::optional<EdgeBoxTree> edge_boxes_;
  std::optional<PointKdTree> kd_;
  FaceBoxTree face_boxes_;
  PushedPairs pushed_;
  std::vector<std::unique_ptr<TriangulationAroundPoint>> fans_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> refused14_;  // per point: (a, b) refused by Rule 14
  std::vector<std::size_t> fan_faces_;  // faces at p when fans_[p] was last given its kept set
  ExactKeys keys_;
  std::priority_queue<EdgePair, std::vector<EdgePair>, LaterPair> queue_;
  StepRules<TriangleCandidate> rules_;
  std::vector<StepRules<TriangleCandidate>> closing_attempts_;  // rules_ with bounds lifted (close_holes)
  const StepRules<TriangleCandidate>* closing_rules_ = nullptr;  // the current attempt's
  std::vector<std::string> closing_lifted_;  // per attempt: the rules it lifts, in words
  std::string lifted_text_;                  // the current attempt's
  std::size_t closed_components_ = 0;
  const bool revisit_ = context_.readings.is("step7_pair_revisit", "until_no_insertion");
  std::vector<EdgePair> refused_;  // the pairs refused since the last round (revisit_)
  std::vector<std::size_t> refusals_;  // per position in rules_
  std::size_t accepted_ = 0, face_exists_ = 0;
};

}  // namespace

Step7Result step7_fill_triangles(const Context& context, const Sdg& graph, Trace& trace,
                                 const std::function<void(double)>& progress) {
  return Filler(context, graph, trace).run(progress);
}

}  // namespace sdg
