#include "cli/explain_story.hpp"

#include "cli/explain_chain.hpp"

#include <algorithm>
#include <cmath>

namespace sdg::cli {
namespace {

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
  story["refused_rings"] = nlohmann::json::array();
  for (std::size_t i : index.refused_rings())
    if (has_consecutive(events[i].candidate, e, true) && story["refused_rings"].size() < 20)
      story["refused_rings"].push_back(with_sentence(events[i]));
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
      reason += " (witness " + events[i].witness_kind + " " + join_indices(events[i].witness, " ") + ")";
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
    r["chain"] = never_considered_chain(index, t);
    for (const auto& c : r["chain"]) reason += "; upstream, " + c["summary"].get<std::string>();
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
  const nlohmann::json why = refusal(index, t);
  story["summary"] = why["reason"];
  if (why.contains("chain")) story["chain"] = why["chain"];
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
    summary += ", Definition 5 sum " + number_text(story["def5_sum_degrees"].get<double>()) + "°";
  story["summary"] = summary + ".";
  return story;
}

}  // namespace sdg::cli
