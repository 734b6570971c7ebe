#include "cli/explain_story.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sdg::cli {
namespace {

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// A count or a position (ranks, face numbers), in full: 14260, not 1.426e+04.
std::string count(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", v);
  return buffer;
}

std::string join(const std::vector<std::size_t>& v, const char* sep, std::size_t limit = 16) {
  std::string out;
  for (std::size_t i = 0; i < v.size() && i < limit; ++i) out += (i ? sep : "") + std::to_string(v[i]);
  if (v.size() > limit) out += std::string(sep) + "… (" + std::to_string(v.size()) + " in all)";
  return out;
}

double value(const TraceEvent& e, const char* name) {
  return e.values.contains(name) ? e.values[name].get<double>() : std::nan("");
}

bool adds_edge(const TraceEvent& e) {
  return e.accepted && e.candidate.size() == 2 && (e.step == 1 || e.step == 2 || e.step == 5 || e.step == 6);
}
bool deletes_edge(const TraceEvent& e) { return e.step == 4 && !e.accepted && e.candidate.size() == 2; }
bool inserts_face(const TraceEvent& e) { return e.step == 7 && e.accepted && e.candidate.size() == 3; }
// The closing pass's take-outs (reading close_holes = on): a face or a chord.
bool takes_out(const TraceEvent& e) { return e.step == 7 && e.rule == "close_holes_take_out"; }

// Is ab an edge of the cycle or path `v` (consecutive, or closing when `closed`)?
bool has_consecutive(const std::vector<std::size_t>& v, const Edge& e, bool closed) {
  for (std::size_t i = 0; i + 1 < v.size() + (closed ? 1 : 0); ++i)
    if (make_edge(v[i], v[(i + 1) % v.size()]) == e) return true;
  return false;
}

nlohmann::json with_sentence(const TraceEvent& e) {
  nlohmann::json j = to_json(e);
  j["sentence"] = event_sentence(e);
  return j;
}

std::string edge_text(const Edge& e) { return std::to_string(e.first) + "–" + std::to_string(e.second); }

}  // namespace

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

std::string event_sentence(const TraceEvent& e) {
  std::string s = "Step " + std::to_string(e.step) + ", " + rule_name(e.rule) + ": ";
  const auto& c = e.candidate;
  if (e.step == 7 && c.size() == 3) {
    s += (e.accepted ? "inserted face " : "refused the edge pair at ") +
         (e.accepted ? join(c, " ") : std::to_string(c[0]) + " (" + std::to_string(c[0]) + "–" + std::to_string(c[1]) +
                                           ", " + std::to_string(c[0]) + "–" + std::to_string(c[2]) + ")");
    if (e.accepted) s += " through the edge pair at " + std::to_string(c[0]);
  } else if (c.size() == 2) {
    // Step 5/6 decisions without a rule name an existing edge or pair they looked at.
    const bool looked_at = !e.accepted && (e.rule == "step5_path_connection" || e.rule == "step6_associated_edges" ||
                                           e.rule == "rule07_search_space");
    s += (e.accepted ? "added edge " : e.step == 4 ? "deleted edge " : looked_at ? "considered edge " : "rejected edge ") +
         std::to_string(c[0]) + "–" + std::to_string(c[1]);
  } else if (c.size() == 1) {
    s += (e.accepted ? "accepted point " : "point ") + std::to_string(c[0]);
  } else if (!c.empty()) {
    s += (e.accepted ? "found " : "rejected ") + std::string(e.rule == "def2_path" ? "path " : "cycle ") + join(c, " ");
  } else {
    s += e.accepted ? "done" : "rejected";
  }
  if (!e.witness_kind.empty()) {
    s += "; witness " + e.witness_kind;
    if (e.witness_kind == "rings") s += " (" + std::to_string(e.witness.size()) + " points)";
    else if (!e.witness.empty()) s += " " + join(e.witness, e.witness_kind == "point" ? " " : "–");
  }
  bool numbers = true;
  if (e.rule.rfind("rule03", 0) == 0 && e.values.contains("limit")) {
    s += "; |ab| = " + fmt(value(e, "length")) + " > " + fmt(value(e, "clustering_factormax")) + " × " +
         fmt(value(e, "nbhd_average_length")) + " = " + fmt(value(e, "limit")) +
         " (clustering_factormax × the average length of the " + count(value(e, "nbhd_edges")) +
         " edges of Nbhd(witness))";
  } else if (e.rule.rfind("rule04", 0) == 0 && e.values.contains("centroid_distance")) {
    s += "; the centroid connection makes " + fmt(value(e, "angle_to_normal1")) + "° and " +
         fmt(value(e, "angle_to_normal2")) + "° with the ring normals (both > " +
         fmt(value(e, "almost_perpendicular_classifier_anglemin")) + "°, Definition 3) and its length " +
         fmt(value(e, "centroid_distance")) + " exceeds the smallest ring distance " +
         fmt(value(e, "smallest_ring_distance"));
  } else if (e.step == 7 && e.values.contains("rank")) {
    s += "; angle " + fmt(value(e, "angle")) + "° at " + std::to_string(c[0]) + ", rank " +
         count(value(e, "rank")) + " in the queue";
    if (e.values.contains("face")) s += ", face number " + count(value(e, "face"));
  } else {
    numbers = false;
    for (const auto& [name, v] : e.values.items()) s += "; " + name + " = " + fmt(v.get<double>());
  }
  if (!e.note.empty() && !(numbers && e.step == 4)) s += " (" + e.note + ")";
  return s;
}

nlohmann::json edge_story(const TraceIndex& index, const Edge& e) {
  nlohmann::json story = {{"kind", "edge"}, {"edge", {e.first, e.second}}};
  std::vector<int> in;
  for (int k = 1; k <= 7; ++k) {
    story["in_stage"][std::to_string(k)] = index.stage_edges(k).count(e) > 0;
    if (index.stage_edges(k).count(e)) in.push_back(k);
  }
  const auto& events = index.events();
  std::string summary;
  story["events"] = nlohmann::json::array();
  for (std::size_t i : index.events_of_edge(e)) {
    story["events"].push_back(with_sentence(events[i]));
    const TraceEvent& x = events[i];
    if (adds_edge(x)) summary += "added in Step " + std::to_string(x.step) + " (" + rule_name(x.rule) + "). ";
    else if (deletes_edge(x)) summary += "deleted in Step 4 by " + rule_name(x.rule) + ". ";
    else if (!x.accepted && x.rule.rfind("rule", 0) == 0)
      summary += "refused in Step " + std::to_string(x.step) + " by " + rule_name(x.rule) + ". ";
  }
  story["features"] = nlohmann::json::array();
  for (const auto* list : {&index.rings(), &index.paths()})
    for (std::size_t i : *list) {
      const TraceEvent& f = events[i];
      const bool ring = f.rule == "def1_ring";
      if (has_consecutive(f.candidate, e, ring || f.note == "a closed path"))
        story["features"].push_back({{"kind", ring ? "ring" : "path"}, {"vertices", f.candidate}, {"line", f.line}});
    }
  story["step7"] = nlohmann::json::array();
  std::size_t faces = 0, refused = 0;
  std::map<std::string, std::size_t> refusals;
  for (std::size_t i : index.step7_events_at_edge(e)) {
    const TraceEvent& x = events[i];
    if (x.accepted) ++faces; else ++refused, ++refusals[x.rule];
    if (story["step7"].size() < 40) story["step7"].push_back(with_sentence(x));
  }
  story["step7_faces"] = faces;
  story["step7_refused_pairs"] = refusals;
  story["witness_for"] = nlohmann::json::array();
  for (std::size_t i : index.events_with_witness_edge(e))
    if (story["witness_for"].size() < 20) story["witness_for"].push_back(with_sentence(events[i]));
  if (in.empty() && index.events_of_edge(e).empty())
    summary += "never a candidate of Steps 1–6 and not in any stage. ";
  else if (in.empty())
    summary += "in no stage. ";
  else {
    summary += "in";
    for (int k : in) summary += k == 7 ? " (after Step 7)" : " SDG(" + std::to_string(k) + ")";
    summary += ". ";
  }
  if (!story["features"].empty()) summary += "part of " + std::to_string(story["features"].size()) + " ring(s)/path(s). ";
  summary += "Step 7: in " + std::to_string(faces) + " inserted face(s), " + std::to_string(refused) + " refused edge pair(s).";
  story["summary"] = summary;
  return story;
}

nlohmann::json refusal(const TraceIndex& index, const Triangle& t) {
  nlohmann::json r = {{"face", t}};
  const auto& events = index.events();
  const auto inserted = index.inserted_faces().find(t);
  if (inserted != index.inserted_faces().end()) {
    r["reason"] = "inserted by sdg: " + event_sentence(events[inserted->second]);
    return r;
  }
  r["events"] = nlohmann::json::array();
  std::string reason;
  for (std::size_t i : index.events_of_triangle(t)) {
    r["events"].push_back(with_sentence(events[i]));
    reason += (reason.empty() ? "" : "; ") + std::string("pair at ") + std::to_string(events[i].candidate[0]) + ": " +
              rule_name(events[i].rule);
    if (!events[i].witness.empty() && events[i].witness_kind != "rings")
      reason += " (witness " + events[i].witness_kind + " " + join(events[i].witness, " ") + ")";
  }
  if (reason.empty()) {
    std::vector<std::string> missing;
    for (const Edge& e : {make_edge(t[0], t[1]), make_edge(t[0], t[2]), make_edge(t[1], t[2])})
      if (!index.stage_edges(6).count(e)) missing.push_back(edge_text(e));
    reason = "never considered: no edge pair of it in Step 7's queue";
    if (!missing.empty()) {
      reason += "; not in SDG(6):";
      for (const auto& m : missing) reason += " " + m;
    }
  }
  r["reason"] = reason;
  return r;
}

nlohmann::json face_story(const TraceIndex& index, const Triangle& t) {
  nlohmann::json story = {{"kind", "face"}, {"face", t}};
  story["inserted"] = index.inserted_faces().count(t) > 0;
  story["edges"] = nlohmann::json::array();
  for (const Edge& e : {make_edge(t[0], t[1]), make_edge(t[0], t[2]), make_edge(t[1], t[2])})
    story["edges"].push_back({{"edge", {e.first, e.second}},
                              {"in_sdg6", index.stage_edges(6).count(e) > 0},
                              {"in_final_graph", index.stage_edges(7).count(e) > 0}});
  story["pairs"] = nlohmann::json::array();
  for (std::size_t i : index.events_of_triangle(t)) story["pairs"].push_back(with_sentence(index.events()[i]));
  story["summary"] = refusal(index, t)["reason"];
  return story;
}

double def5_sum_degrees(const std::vector<std::array<double, 3>>& points, std::size_t p,
                        const std::vector<Triangle>& faces_at_p) {
  std::map<std::size_t, std::vector<std::size_t>> opposite;  // x -> the third points y of faces p x y
  for (const Triangle& f : faces_at_p) {
    std::vector<std::size_t> o;
    for (std::size_t v : f)
      if (v != p) o.push_back(v);
    opposite[o[0]].push_back(o[1]);
    opposite[o[1]].push_back(o[0]);
  }
  auto sub = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  double sum = 0;
  for (const auto& [x, ys] : opposite) {
    if (ys.size() != 2) continue;
    const auto d = sub(points[x], points[p]);
    const double dd = dot(d, d);
    auto perp = [&](std::size_t y) {
      const auto w = sub(points[y], points[p]);
      const double s = dot(w, d) / dd;
      return std::array<double, 3>{w[0] - s * d[0], w[1] - s * d[1], w[2] - s * d[2]};
    };
    const auto u = perp(ys[0]), v = perp(ys[1]);
    const double n = std::sqrt(dot(u, u) * dot(v, v));
    if (n > 0) sum += std::acos(std::clamp(dot(u, v) / n, -1.0, 1.0)) * 180 / M_PI;
  }
  return sum;
}

nlohmann::json point_story(const TraceIndex& index, std::size_t p, const std::vector<std::array<double, 3>>* points) {
  nlohmann::json story = {{"kind", "point"}, {"point", p}};
  const std::size_t emst = index.degree(1, p);
  story["emst_degree"] = emst;
  story["leaf"] = emst == 1;
  for (int k = 1; k <= 7; ++k) story["degree"][k == 7 ? "after_step7" : "SDG(" + std::to_string(k) + ")"] = index.degree(k, p);
  const auto& events = index.events();
  story["events"] = nlohmann::json::array();
  for (std::size_t i : index.events_of_point(p)) {
    const TraceEvent& e = events[i];
    if (e.step == 1 && !e.accepted) continue;  // Kruskal's cycle rejections say little about p
    story["events"].push_back(with_sentence(e));
  }
  story["rings"] = nlohmann::json::array();
  story["paths"] = nlohmann::json::array();
  for (std::size_t i : index.rings())
    if (std::count(events[i].candidate.begin(), events[i].candidate.end(), p)) story["rings"].push_back(events[i].candidate);
  for (std::size_t i : index.paths())
    if (std::count(events[i].candidate.begin(), events[i].candidate.end(), p)) story["paths"].push_back(events[i].candidate);
  const std::vector<Triangle> faces = index.inserted_faces_at(p);
  story["faces"] = nlohmann::json::array();
  for (const Triangle& t : faces) {
    const TraceEvent& e = events[index.inserted_faces().at(t)];
    story["faces"].push_back({{"face", t}, {"number", e.values.value("face", -1.0)}, {"rank", e.values.value("rank", -1.0)}});
  }
  if (points && p < points->size())
    story["def5_sum_degrees"] = def5_sum_degrees(*points, p, faces);
  std::string summary = "EMST degree " + std::to_string(emst) + (emst == 1 ? " (a leaf)" : "") + "; " +
                        std::to_string(story["rings"].size()) + " ring(s), " + std::to_string(story["paths"].size()) +
                        " path(s); " + std::to_string(faces.size()) + " final face(s)";
  if (story.contains("def5_sum_degrees"))
    summary += ", Definition 5 sum " + fmt(story["def5_sum_degrees"].get<double>()) + "°";
  story["summary"] = summary + ".";
  return story;
}

std::string story_text(const nlohmann::json& s) {
  std::ostringstream out;
  auto sentences = [&](const char* title, const nlohmann::json& list) {
    if (list.empty()) return;
    out << title << ":\n";
    for (const auto& e : list) out << "  [trace line " << e["line"].get<std::size_t>() << "] " << e["sentence"].get<std::string>() << '\n';
  };
  const std::string kind = s["kind"];
  if (kind == "edge") {
    out << "edge " << s["edge"][0] << "–" << s["edge"][1] << ": " << s["summary"].get<std::string>() << '\n';
    out << "stages:";
    for (int k = 1; k <= 6; ++k) out << " SDG(" << k << ") " << (s["in_stage"][std::to_string(k)].get<bool>() ? "yes" : "no");
    out << '\n';
    sentences("decisions on this edge", s["events"]);
    for (const auto& f : s["features"]) {
      std::vector<std::size_t> v = f["vertices"];
      out << "  " << f["kind"].get<std::string>() << " (Step 3, trace line " << f["line"] << "): " << join(v, " ", 40) << '\n';
    }
    sentences("Step 7 edge pairs with this edge", s["step7"]);
    sentences("decisions where this edge was the witness", s["witness_for"]);
  } else if (kind == "face") {
    out << "face " << s["face"][0] << ' ' << s["face"][1] << ' ' << s["face"][2] << ": " << s["summary"].get<std::string>() << '\n';
    for (const auto& e : s["edges"])
      out << "  edge " << e["edge"][0] << "–" << e["edge"][1] << ": " << (e["in_sdg6"].get<bool>() ? "in" : "not in")
          << " SDG(6)" << (e["in_final_graph"].get<bool>() ? ", in the final graph" : "") << '\n';
    sentences("its edge pairs in Step 7 (queue order)", s["pairs"]);
  } else {
    out << "point " << s["point"] << ": " << s["summary"].get<std::string>() << '\n';
    out << "degree:";
    for (const auto& [k, d] : s["degree"].items()) out << ' ' << k << ' ' << d;
    out << '\n';
    sentences("decisions on its edges (Steps 1–6)", s["events"]);
    for (const auto& r : s["rings"]) out << "  ring: " << join(r.get<std::vector<std::size_t>>(), " ", 40) << '\n';
    for (const auto& r : s["paths"]) out << "  path: " << join(r.get<std::vector<std::size_t>>(), " ", 40) << '\n';
    if (!s["faces"].empty()) {
      out << "final faces (Step 7):\n";
      for (const auto& f : s["faces"])
        out << "  " << f["face"][0] << ' ' << f["face"][1] << ' ' << f["face"][2] << " (face number "
            << count(f["number"].get<double>()) << ", rank " << count(f["rank"].get<double>()) << ")\n";
    }
  }
  return out.str();
}

}  // namespace sdg::cli
