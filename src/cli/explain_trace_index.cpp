#include "cli/explain_trace_index.hpp"

#include <algorithm>

namespace sdg::cli {

bool adds_edge(const TraceEvent& e) {
  return e.accepted && e.candidate.size() == 2 && (e.step == 1 || e.step == 2 || e.step == 5 || e.step == 6);
}
bool deletes_edge(const TraceEvent& e) { return e.step == 4 && !e.accepted && e.candidate.size() == 2; }
bool inserts_face(const TraceEvent& e) { return e.step == 7 && e.accepted && e.candidate.size() == 3; }
bool takes_out(const TraceEvent& e) { return e.step == 7 && e.rule == "close_holes_take_out"; }


Edge make_edge(std::size_t a, std::size_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }
Triangle make_triangle(std::size_t a, std::size_t b, std::size_t c) {
  Triangle t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

TraceIndex::TraceIndex(std::vector<TraceEvent> events) : events_(std::move(events)) {
  std::set<Edge> current;
  for (int k = 1; k <= 7; ++k) {
    for (std::size_t i = 0; i < events_.size(); ++i) {
      const TraceEvent& e = events_[i];
      if (e.step != k) continue;
      if (adds_edge(e)) current.insert(make_edge(e.candidate[0], e.candidate[1]));
      if (deletes_edge(e)) current.erase(make_edge(e.candidate[0], e.candidate[1]));
      if (inserts_face(e)) {
        current.insert(make_edge(e.candidate[1], e.candidate[2]));
        inserted_[make_triangle(e.candidate[0], e.candidate[1], e.candidate[2])] = i;
      }
      if (takes_out(e) && e.candidate.size() == 3) inserted_.erase(make_triangle(e.candidate[0], e.candidate[1], e.candidate[2]));
      if (takes_out(e) && e.candidate.size() == 2) current.erase(make_edge(e.candidate[0], e.candidate[1]));
    }
    stages_.push_back(current);
    std::map<std::size_t, std::size_t> degree;
    for (const Edge& e : current) ++degree[e.first], ++degree[e.second];
    degrees_.push_back(std::move(degree));
  }
  for (const auto& [t, i] : inserted_)
    for (std::size_t v : t) faces_at_[v].push_back(t);
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const TraceEvent& e = events_[i];
    for (std::size_t v : e.candidate) max_index_ = std::max(max_index_, v);
    if (e.candidate.size() == 2) by_edge_[make_edge(e.candidate[0], e.candidate[1])].push_back(i);
    if (e.step == 7 && e.candidate.size() == 3) {
      const Triangle t = make_triangle(e.candidate[0], e.candidate[1], e.candidate[2]);
      by_triangle_[t].push_back(i);
      for (const Edge& side : {make_edge(t[0], t[1]), make_edge(t[0], t[2]), make_edge(t[1], t[2])})
        by_triangle_edge_[side].push_back(i);
    }
    if (e.witness_kind == "edge" && e.witness.size() == 2) by_witness_edge_[make_edge(e.witness[0], e.witness[1])].push_back(i);
    if (e.step <= 6 && e.candidate.size() <= 2)
      for (std::size_t v : e.candidate) by_point_[v].push_back(i);
    if (e.accepted && e.rule == "def1_ring") rings_.push_back(i);
    if (e.accepted && e.rule == "def2_path") paths_.push_back(i);
    if (!e.accepted && e.rule == "def1_ring") refused_rings_.push_back(i);
  }
}

std::vector<std::size_t> TraceIndex::events_of_edge(const Edge& e) const {
  const auto it = by_edge_.find(e);
  return it == by_edge_.end() ? std::vector<std::size_t>{} : it->second;
}
std::vector<std::size_t> TraceIndex::events_of_triangle(const Triangle& t) const {
  const auto it = by_triangle_.find(t);
  return it == by_triangle_.end() ? std::vector<std::size_t>{} : it->second;
}
std::vector<std::size_t> TraceIndex::events_with_witness_edge(const Edge& e) const {
  const auto it = by_witness_edge_.find(e);
  return it == by_witness_edge_.end() ? std::vector<std::size_t>{} : it->second;
}
std::size_t TraceIndex::degree(int k, std::size_t p) const {
  const auto& d = degrees_.at(k - 1);
  const auto it = d.find(p);
  return it == d.end() ? 0 : it->second;
}
std::vector<Triangle> TraceIndex::inserted_faces_at(std::size_t p) const {
  const auto it = faces_at_.find(p);
  return it == faces_at_.end() ? std::vector<Triangle>{} : it->second;
}
std::vector<std::size_t> TraceIndex::step7_events_at_edge(const Edge& e) const {
  const auto it = by_triangle_edge_.find(e);
  return it == by_triangle_edge_.end() ? std::vector<std::size_t>{} : it->second;
}
std::vector<std::size_t> TraceIndex::events_of_point(std::size_t p) const {
  const auto it = by_point_.find(p);
  return it == by_point_.end() ? std::vector<std::size_t>{} : it->second;
}

}  // namespace sdg::cli
