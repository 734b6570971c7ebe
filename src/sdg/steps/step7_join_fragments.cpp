// Extension beyond the paper, the last part of the closing pass (reading
// close_holes = on, docs/spec/readings.md#close_holes): joining what the fill
// left apart to its object's surface.
// - A fragment is a piece (faces joined through edges) of an object (a
//   component of the graph) that is not the object's largest piece. Its
//   faces are taken out and its points, with their graph neighbours, filled
//   again by the pass's attempts; the join is kept when every point of the
//   fragment ends with one fan, no other point has more fans than before,
//   and there is one piece less. Otherwise the fragment is put back.
// - Then each point in no face that has a graph edge, the same way: kept when
//   it ends with one fan and no piece is added. If that fails, the faces at
//   its graph neighbours are taken out and the region refilled with it
//   (refill_band): kept when it closes as before and the point has one fan.
#include "sdg/steps/step7_filler.hpp"

#include "sdg/graph/partition.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace sdg::step7 {

// The pieces: sorted lists of face ids joined through edges, in order of their first face.
std::vector<std::vector<std::size_t>> Filler::pieces() const {
  Partition joined(faces_.size());
  for (std::size_t id = 0; id < faces_.size(); ++id) {
    const Face& f = faces_.faces()[id];
    for (int k = 0; k < 3; ++k)
      for (std::size_t other : faces_.at_edge(f[k], f[(k + 1) % 3])) joined.unite(id, other);
  }
  std::map<std::size_t, std::size_t> piece_of_root;
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t id = 0; id < faces_.size(); ++id) {
    const auto [it, fresh] = piece_of_root.emplace(joined.find(id), out.size());
    if (fresh) out.emplace_back();
    out[it->second].push_back(id);
  }
  return out;
}

// The object of each point: the smallest point of its component in the graph.
std::vector<std::size_t> Filler::objects() const {
  Partition components(points_.size());
  for (const EdgeKey& e : graph_.edges()) components.unite(e.first, e.second);
  std::map<std::size_t, std::size_t> smallest;  // root -> smallest point of its class
  for (std::size_t k = 0; k < points_.size(); ++k) smallest.emplace(components.find(k), k);
  std::vector<std::size_t> object(points_.size());
  for (std::size_t k = 0; k < points_.size(); ++k) object[k] = smallest.at(components.find(k));
  return object;
}

// The smallest fragment not yet tried (ties: the earliest face); none when
// every object is one piece.
std::optional<std::vector<Face>> Filler::next_fragment(const std::set<std::vector<Face>>& tried) const {
  const std::vector<std::size_t> object = objects();
  const auto all = pieces();
  auto object_of = [&](const std::vector<std::size_t>& piece) { return object[faces_.faces()[piece.front()][0]]; };
  std::map<std::size_t, std::size_t> largest;  // object -> its largest piece
  for (std::size_t k = 0; k < all.size(); ++k) {
    const auto it = largest.find(object_of(all[k]));
    if (it == largest.end() || all[k].size() > all[it->second].size()) largest[object_of(all[k])] = k;
  }
  std::optional<std::vector<Face>> smallest;
  for (std::size_t k = 0; k < all.size(); ++k) {
    if (largest[object_of(all[k])] == k) continue;
    std::vector<Face> faces;
    for (std::size_t id : all[k]) faces.push_back(faces_.faces()[id]);
    if (tried.count(faces)) continue;
    if (!smallest || faces.size() < smallest->size()) smallest = std::move(faces);
  }
  return smallest;
}

void Filler::join_fragments() {
  std::set<std::vector<Face>> tried;
  while (auto fragment = next_fragment(tried)) {
    tried.insert(*fragment);
    std::set<std::size_t> own;
    for (const Face& f : *fragment) own.insert(f.begin(), f.end());
    join(*fragment, own, true);
  }
  for (std::size_t x = 0; x < points_.size(); ++x)
    if (faces_.at_vertex(x).empty() && graph_.degree(x) > 0 && !join({}, {x}, false)) join_widened(x);
}

// A point x in no face whose graph neighbours' umbrellas leave it no edge
// pair (typically a leaf at a point whose umbrella is closed): the faces at
// its graph neighbours are taken out and the region refilled (refill_band),
// the edge pairs with x first, so that the old umbrella is not simply made
// again; kept when x ends with one fan and the region closes as before.
bool Filler::join_widened(std::size_t x) {
  const std::vector<std::size_t> near = graph_.neighbours(x);
  return refill_band(std::set<std::size_t>(near.begin(), near.end()), {}, {x},
                     "widened by one ring to take in a point in no face", 7, x);
}

// Takes out `fragment`, fills from the pairs at `own` and their graph
// neighbours; kept when every point of `own` has one fan, no other of those
// points has more fans than before, and the pieces are fewer (one_piece_less)
// or not more. Otherwise everything is put back as it was.
bool Filler::join(const std::vector<Face>& fragment, const std::set<std::size_t>& own, bool one_piece_less) {
  const std::size_t pieces_before = pieces().size();
  if (!fragment.empty()) {
    const std::set<Face> out(fragment.begin(), fragment.end());
    std::vector<Face> kept;
    for (const Face& f : faces_.faces())
      if (!out.count(f)) kept.push_back(f);
    rebuild_faces(kept);
  }
  std::set<std::size_t> around;
  for (std::size_t v : own) {
    fans_.reset(v);
    around.insert(v);
    for (std::size_t w : graph_.neighbours(v)) around.insert(w);
  }
  std::map<std::size_t, std::size_t> fans_before;
  for (std::size_t x : around) fans_before[x] = fan_count(x);
  auto joined = [&](const std::vector<EdgeKey>&) {
    for (const auto& [x, before] : fans_before) {
      const std::size_t now = fan_count(x);
      if (own.count(x) ? now != 1 : now > std::max<std::size_t>(before, 1)) return false;
    }
    const std::size_t now = pieces().size();
    return one_piece_less ? now < pieces_before : now <= pieces_before;
  };
  if (fill_by_attempts(std::vector<std::size_t>(around.begin(), around.end()), joined)) {
    for (const Face& f : fragment)
      if (!faces_.contains(f)) record_taken_out(f, "a fragment of its object, joined to the object's surface");
    return true;
  }
  for (const Face& f : fragment) add_face(f);
  for (std::size_t v : own) fans_.reset(v);
  return false;
}

}  // namespace sdg::step7
