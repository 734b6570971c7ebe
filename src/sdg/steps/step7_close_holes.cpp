// Extension beyond the paper: closing the holes (reading close_holes = on,
// docs/spec/readings.md#close_holes). Each boundary loop (traced within
// fans, with the points in no face that have an edge to it) is filled by the
// same edge-pair procedure restricted to its points: first with Rule 13
// lifted, then Rules 13 and 2, then 13, 2 and 12, then 13, 2, 12 and 11
// (a point of the opposite wall of a thin part above the gap), with Rule 3 on every
// new edge; a fill is kept when it closes the loop (no edge of it or of the
// fill with one triangle left, no point with more fans than before), and
// undone otherwise. A loop that does not close is tried again without its
// chords (graph edges between two of its points that no triangle took), then
// widened by one ring (the faces at its points taken out and filled again),
// then widened again without the band's Step 2, 5 and 6 edges.
//
// Before filling, the pass takes out what keeps a loop from closing: at a
// point with several fans, every fan but one (the largest closed fan, else
// the largest fan; ties: the fan with the earliest face), and every piece of
// at most two faces. At a loop that does not close, the faces taken out at
// its points are put back where a corner would otherwise be left with no
// face; the other ones (extra fans, flaps) stay out. Last, fragments and
// unused points are joined to their object's surface
// (step7_join_fragments.cpp), and the extra fans still left are taken out,
// so the mesh is a manifold. Every face taken out or put back is traced.
#include "sdg/steps/step7_filler.hpp"

#include "sdg/graph/partition.hpp"
#include "sdg/rules/registry.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <queue>
#include <set>

namespace sdg::step7 {

// The closing pass's attempts: Rule 13 lifted; then Rule 2 as well; then Rule 12; then Rule 11.
// Each attempt's note names the rules it lifts among those in force, and the
// rules that still hold when some of Step 7's rules are disabled.
void Filler::bind_closing_attempts() {
  const std::vector<std::vector<std::string>> lifted = {
      {"rule13"}, {"rule13", "rule02"}, {"rule13", "rule02", "rule12"}, {"rule13", "rule02", "rule12", "rule11"}};
  std::set<std::string> in_force;
  for (const auto& r : rules_) in_force.insert(r.name);
  const std::vector<std::string> step_rules = paper_rules_by_number(rules_of_step(7));
  const bool all_in_force =
      std::all_of(step_rules.begin(), step_rules.end(), [&](const std::string& n) { return in_force.count(n) > 0; });
  for (const auto& names : lifted) {
    closing_attempts_.emplace_back();
    std::vector<std::string> off, held;
    for (const std::string& n : names)
      if (in_force.count(n)) off.push_back(n);
    for (const auto& r : rules_)
      if (std::find(names.begin(), names.end(), r.name) == names.end()) {
        closing_attempts_.back().push_back(r);
        held.push_back(r.name);
      }
    const std::string held_words = rules_in_words(paper_rules_by_number(held));
    const std::string holds = all_in_force     ? "every other rule holds"
                              : held_words.empty() ? "no other rule in force"
                                                   : held_words + (held_words.rfind("Rules ", 0) == 0 ? " hold" : " holds");
    closing_notes_.push_back((off.empty() ? std::string("no rule") : rules_in_words(off)) +
                             " lifted, Rule 3 on its new edges, " + holds);
  }
}

void Filler::close_holes() {
  const std::vector<Face> removed = faces_to_take_out();
  take_out_faces(removed, "an extra fan at one of its corners, or a piece of at most two faces");
  for (const BoundaryLoop& loop : boundary_loops()) {
    if (close_loop(loop) || close_widened(loop)) continue;
    // put back the faces taken out at its points that a point needs (one of
    // its corners has no face left); the others (extra fans, flaps) stay out
    const std::set<std::size_t> members(loop.points.begin(), loop.points.end());
    for (const Face& f : removed)
      if (members.count(f[0]) || members.count(f[1]) || members.count(f[2])) {
        if (faces_.contains(f)) continue;
        if (std::all_of(f.begin(), f.end(), [&](std::size_t v) { return !faces_.at_vertex(v).empty(); })) continue;
        add_face(f);
        record_taken_out(f, "its loop did not close and a corner has no other face", true);
        for (std::size_t v : f) fans_.reset(v);
      }
  }
  join_fragments();
  take_out_extra_fans();
}

// Takes `out` out of FT for good, each face traced (in the order given) with `why`.
void Filler::take_out_faces(const std::vector<Face>& out, const char* why) {
  if (out.empty()) return;
  const std::set<Face> gone(out.begin(), out.end());
  std::vector<Face> kept;
  for (const Face& f : faces_.faces())
    if (!gone.count(f)) kept.push_back(f);
  rebuild_faces(kept);
  for (const Face& f : out) {
    record_taken_out(f, why);
    for (std::size_t v : f) fans_.reset(v);
  }
}

void Filler::record_taken_out_chord(const EdgeKey& e) {
  if (!trace_.enabled()) return;
  Decision d;
  d.step = 7;
  d.rule = "close_holes_take_out";
  d.candidate = {e.first, e.second};
  d.note = "closing pass: edge taken out (no triangle of the closed loop takes it)";
  trace_.record(std::move(d));
}

void Filler::record_taken_out(const Face& f, const char* why, bool put_back) {
  if (!trace_.enabled()) return;
  Decision d;
  d.step = 7;
  d.rule = put_back ? "close_holes_put_back" : "close_holes_take_out";
  d.candidate = {f[0], f[1], f[2]};
  d.accepted = put_back;
  d.note = std::string(put_back ? "closing pass: face put back (" : "closing pass: face taken out (") + why + ")";
  trace_.record(std::move(d));
}

void Filler::rebuild_faces(const std::vector<Face>& faces) {
  faces_ = FaceSet(points_.size());
  face_boxes_ = FaceBoxTree();
  for (const Face& f : faces) add_face(f);
}

// The fans at x: groups of face ids joined through the edges at x, each
// sorted, in order of their first face.
std::vector<std::vector<std::size_t>> Filler::fans_at(std::size_t x) const {
  const auto& ids = faces_.at_vertex(x);
  Partition fans(ids.size());
  std::map<std::size_t, std::size_t> first_at;  // the other corner -> the first face at x with it
  for (std::size_t k = 0; k < ids.size(); ++k)
    for (std::size_t v : faces_.faces()[ids[k]]) {
      if (v == x) continue;
      const auto [it, fresh] = first_at.emplace(v, k);
      if (!fresh) fans.unite(k, it->second);
    }
  std::map<std::size_t, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < ids.size(); ++k) groups[fans.find(k)].push_back(ids[k]);
  std::vector<std::vector<std::size_t>> out;
  for (auto& [root, members] : groups) out.push_back(std::move(members));
  std::sort(out.begin(), out.end());
  return out;
}

bool Filler::fan_is_closed(std::size_t x, const std::vector<std::size_t>& fan) const {
  std::map<std::size_t, int> seen;
  for (std::size_t id : fan)
    for (std::size_t v : faces_.faces()[id])
      if (v != x) ++seen[v];
  return std::all_of(seen.begin(), seen.end(), [](const auto& kv) { return kv.second == 2; });
}

// The fans at x but the one the pass keeps (the largest closed fan, else the
// largest fan; ties: the first).
std::vector<std::vector<std::size_t>> Filler::extra_fans(std::size_t x) const {
  auto fans = fans_at(x);
  if (fans.size() < 2) return {};
  std::size_t keep = 0;
  bool keep_closed = fan_is_closed(x, fans[0]);
  for (std::size_t k = 1; k < fans.size(); ++k) {
    const bool closed = fan_is_closed(x, fans[k]);
    if (std::make_pair(closed, fans[k].size()) > std::make_pair(keep_closed, fans[keep].size())) {
      keep = k;
      keep_closed = closed;
    }
  }
  fans.erase(fans.begin() + std::ptrdiff_t(keep));
  return fans;
}

std::vector<Face> Filler::faces_to_take_out() const {
  std::set<std::size_t> out;
  for (std::size_t x = 0; x < points_.size(); ++x)
    for (const auto& fan : extra_fans(x)) out.insert(fan.begin(), fan.end());
  for (const std::vector<std::size_t>& piece : pieces())
    if (piece.size() <= 2) out.insert(piece.begin(), piece.end());
  std::vector<Face> faces;
  for (std::size_t id : out) faces.push_back(faces_.faces()[id]);
  return faces;
}

// Last, at a bow-tie vertex the pass could not repair: the faces of each
// extra fan are taken out when every corner of every one of them keeps
// another face (no point is left in no face; the flap's edges become border).
// Then, at a bow-tie vertex still left, each extra fan is taken out all the
// same, its corners without another face left in no face: the mesh is a
// manifold, a point in no face is reported as unused. Repeated until no
// point has two fans (taking a fan out can split a fan at one of its corners).
void Filler::take_out_extra_fans() {
  for (std::size_t x = 0; x < points_.size(); ++x)
    while (take_out_one_extra_fan(x, false)) {
    }
  for (bool again = true; again;) {
    again = false;
    for (std::size_t x = 0; x < points_.size(); ++x)
      while (take_out_one_extra_fan(x, true)) again = true;
  }
}

// The first extra fan at x whose corners all keep another face (or, with
// `even_if_unused`, the first extra fan at x), taken out.
bool Filler::take_out_one_extra_fan(std::size_t x, bool even_if_unused) {
  for (const auto& fan : extra_fans(x)) {
    std::map<std::size_t, std::size_t> lost;  // corner -> faces of the fan at it
    for (std::size_t id : fan)
      for (std::size_t v : faces_.faces()[id]) ++lost[v];
    const bool corners_keep_a_face = std::all_of(
        lost.begin(), lost.end(), [&](const auto& kv) { return faces_.at_vertex(kv.first).size() > kv.second; });
    if (!corners_keep_a_face && !even_if_unused) continue;
    std::vector<Face> out;
    for (std::size_t id : fan) out.push_back(faces_.faces()[id]);
    take_out_faces(out, corners_keep_a_face
                            ? "an extra fan at a bow-tie vertex that the pass could not join"
                            : "an extra fan at a bow-tie vertex that the pass could not join; its corners without "
                              "another face are left in no face");
    return true;
  }
  return false;
}

// The boundary loops, traced through fans: from an edge xy with one triangle,
// at y the loop continues along the other edge with one triangle of the fan of
// y that holds that triangle. In increasing size, ties by their smallest point.
std::vector<Filler::BoundaryLoop> Filler::boundary_loops() const {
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
std::vector<std::size_t> Filler::open_neighbours(std::size_t x) const {
  std::vector<std::size_t> out;
  for (std::size_t y : graph_.neighbours(x))
    if (faces_.at_edge(x, y).size() < 2) out.push_back(y);
  return out;
}

// The number of fans of the faces at x (joined through the edges at x).
std::size_t Filler::fan_count(std::size_t x) const { return fans_at(x).size(); }

// Fills the loop; kept when none of its edges and of the new edges has one
// triangle left, no point of it has more fans than before, and each point
// of it that had no face has one closed fan. When no attempt closes it, the
// attempts again without the loop's chords: graph edges between two of its
// points that no triangle took, which Rule 1 keeps every fill from crossing.
bool Filler::close_loop(const BoundaryLoop& loop) {
  std::map<std::size_t, std::size_t> fans_before;
  for (std::size_t x : loop.points) fans_before[x] = fan_count(x);
  auto closed_test = [&](const std::vector<EdgeKey>& new_edges) {
    return !has_open_edge(loop.edges) && !has_open_edge(new_edges) && fans_hold(fans_before, false);
  };
  if (fill_by_attempts(loop.points, closed_test)) return true;
  const std::set<std::size_t> members(loop.points.begin(), loop.points.end());
  std::vector<std::pair<EdgeKey, EdgeInfo>> chords;
  for (std::size_t x : loop.points)
    for (std::size_t y : graph_.neighbours(x))
      if (x < y && members.count(y) && faces_.at_edge(x, y).empty()) chords.push_back({edge_key(x, y), graph_.info(x, y)});
  if (chords.empty()) return false;
  for (const auto& chord : chords) graph_.remove_edge(chord.first.first, chord.first.second);
  for (std::size_t x : loop.points) fans_.reset(x);
  if (fill_by_attempts(loop.points, closed_test)) {
    for (const auto& chord : chords) record_taken_out_chord(chord.first);
    return true;
  }
  restore_edges(chords);
  for (std::size_t x : loop.points) fans_.reset(x);
  return false;
}

// A loop that did not close, widened by one ring: the faces at its points
// are taken out and the wider hole filled by the same attempts (refill_band),
// first from the edges of SDG(6), then, when that does not close it, also
// without the edges of Steps 2, 5 and 6 that lose all their faces (a Step 6
// edge across a thin part that Rule 1 keeps every fill from crossing); the
// EMST's edges always stay (Assumption 1).
bool Filler::close_widened(const BoundaryLoop& loop) {
  std::set<std::size_t> rim;
  for (const EdgeKey& e : loop.edges) rim.insert({e.first, e.second});
  const std::set<std::size_t> region(loop.points.begin(), loop.points.end());
  return refill_band(rim, loop.edges, region, "its loop was widened by one ring", 7) ||
         refill_band(rim, loop.edges, region, "its loop was widened by one ring, without its Step 2, 5 and 6 edges", 2);
}

// Takes out every face at a point of `rim` (the band) with the edges of
// steps freed_from_step..7 that lose all their faces, and fills the region
// (`region`, the band's points and the points in no face next to them) by
// the pass's attempts, from
// pairs within it; kept when no edge of the band, of `watched` or of the fill
// has one triangle left, no point has more fans than before, a point that had
// no face has one fan and no point that had a face is left without one, and
// the pieces are not more; otherwise the faces and edges are put back.
bool Filler::refill_band(const std::set<std::size_t>& rim, const std::vector<EdgeKey>& watched_seed,
                         std::set<std::size_t> region, const char* why, std::size_t freed_from_step,
                         std::optional<std::size_t> first) {
  const std::vector<Face> all = faces_.faces();
  const std::size_t pieces_before = pieces().size();
  std::vector<Face> kept, band;
  for (const Face& f : all) (rim.count(f[0]) || rim.count(f[1]) || rim.count(f[2]) ? band : kept).push_back(f);
  std::set<EdgeKey> watched(watched_seed.begin(), watched_seed.end());
  for (const Face& f : band)
    for (int k = 0; k < 3; ++k) {
      watched.insert(edge_key(f[k], f[(k + 1) % 3]));
      region.insert(f[k]);
    }
  std::map<std::size_t, std::size_t> fans_before;
  for (std::size_t x : region) fans_before[x] = fan_count(x);
  rebuild_faces(kept);
  // The band's edges of steps freed_from_step..7 go with its faces: with 7
  // the wider hole is filled from the edges of SDG(6) (and Definition 5's
  // search stays as small as in the main fill).
  std::vector<std::pair<EdgeKey, EdgeInfo>> freed;
  for (const EdgeKey& e : watched)
    if (faces_.at_edge(e.first, e.second).empty() && graph_.has_edge(e.first, e.second) &&
        graph_.info(e.first, e.second).step >= freed_from_step)
      freed.push_back({e, graph_.info(e.first, e.second)});
  for (const auto& edge : freed) graph_.remove_edge(edge.first.first, edge.first.second);
  for (std::size_t x : std::vector<std::size_t>(region.begin(), region.end())) {
    fans_.reset(x);
    for (std::size_t w : graph_.neighbours(x))
      if (faces_.at_vertex(w).empty()) region.insert(w);
  }
  const std::vector<EdgeKey> watched_edges(watched.begin(), watched.end());
  auto closed_test = [&](const std::vector<EdgeKey>& new_edges) {
    return !has_open_edge(watched_edges) && !has_open_edge(new_edges) && fans_hold(fans_before, true) &&
           pieces().size() <= pieces_before;
  };
  if (fill_by_attempts(std::vector<std::size_t>(region.begin(), region.end()), closed_test, {&region, first})) {
    for (const Face& f : band)
      if (!faces_.contains(f)) record_taken_out(f, why);
    for (const auto& edge : freed)
      if (!graph_.has_edge(edge.first.first, edge.first.second)) record_taken_out_chord(edge.first);
    return true;
  }
  restore_edges(freed);
  rebuild_faces(all);
  for (std::size_t x : region) fans_.reset(x);
  return false;
}

// The pass's attempts in turn (Rule 13 lifted, then Rules 13 and 2, ...),
// until one fill from the pairs at `points` passes `test`.
bool Filler::fill_by_attempts(const std::vector<std::size_t>& points,
                              const std::function<bool(const std::vector<EdgeKey>&)>& test, const FillScope& scope) {
  for (std::size_t k = 0; k < closing_attempts_.size(); ++k) {
    closing_rules_ = &closing_attempts_[k];
    closing_note_ = closing_notes_[k];
    if (close_component(points, test, scope)) return true;
  }
  return false;
}

// Is any of `edges` left with exactly one triangle?
bool Filler::has_open_edge(const std::vector<EdgeKey>& edges) const {
  return std::any_of(edges.begin(), edges.end(), [&](const EdgeKey& e) { return faces_.at_edge(e.first, e.second).size() == 1; });
}

// No point has more fans than before (at most one where it had none), a
// point that had no face has exactly one fan, and with keep_every_face no
// point that had a face is left without one.
bool Filler::fans_hold(const std::map<std::size_t, std::size_t>& fans_before, bool keep_every_face) const {
  for (const auto& [x, before] : fans_before) {
    const std::size_t now = fan_count(x);
    if (now > std::max<std::size_t>(before, 1)) return false;
    if (before == 0 && now != 1) return false;
    if (keep_every_face && now == 0 && before > 0) return false;
  }
  return true;
}

void Filler::add_face(const Face& f) {
  faces_.add(f);
  face_boxes_.insert(faces_.size() - 1, triangle_box(points_, f));
}

// Puts back graph edges the pass took out, with their step, features and id.
void Filler::restore_edges(const std::vector<std::pair<EdgeKey, EdgeInfo>>& edges) {
  for (const auto& [e, info] : edges) {
    graph_.add_edge(e.first, e.second, info.step);
    graph_.info(e.first, e.second) = info;
  }
}

// Rule 3's condition 1 on a new edge ab of the closing pass, in the graph
// with ab: |ab| at most clustering_factormax times the average length of the
// edges near each end. The pass adds only edges that Step 4 would keep: a
// chord across a real hole is long against the edges around its ends, the
// closing edge of a void of a random sample is not (docs/spec/readings.md).
Verdict Filler::closing_edge_rule03(std::size_t a, std::size_t b) {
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

bool Filler::close_component(std::vector<std::size_t> points,
                             const std::function<bool(const std::vector<EdgeKey>&)>& closed_test,
                             const FillScope& scope) {
  const std::size_t faces_before = faces_.size();
  std::vector<EdgeKey> new_edges;
  std::vector<Decision> decisions, refusals;
  EdgePairQueue queue(LaterPair{&keys_}), later(LaterPair{&keys_});  // later: pairs without scope.first
  std::set<std::array<std::size_t, 3>> pushed;
  auto push = [&](std::size_t p, std::size_t a, std::size_t b) {
    if (a > b) std::swap(a, b);
    const auto* within = scope.within;
    if (within && (!within->count(p) || !within->count(a) || !within->count(b))) return;
    if (!pushed.insert({p, a, b}).second) return;
    const bool first = !scope.first || *scope.first == p || *scope.first == a || *scope.first == b;
    (first ? queue : later).push(make_pair_at(points_, keys_, p, a, b));
  };
  for (std::size_t x : points) {
    const std::vector<std::size_t> open = open_neighbours(x);
    for (std::size_t i = 0; i < open.size(); ++i)
      for (std::size_t j = i + 1; j < open.size(); ++j) push(x, open[i], open[j]);
  }
  while (!queue.empty() || !later.empty()) {
    EdgePairQueue& from = queue.empty() ? later : queue;
    const EdgePair e = from.top();
    from.pop();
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
    add_face(t);
    if (graph_.add_edge(e.a, e.b, 7)) {
      new_edges.push_back(edge_key(e.a, e.b));
      overlay_index_.edge_added(edge_key(e.a, e.b));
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
      d.note = "closing pass (beyond the paper): " + closing_note_;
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
  for (std::size_t x : points) fans_.reset(x);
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

}  // namespace sdg::step7
