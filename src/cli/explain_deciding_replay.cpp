#include "cli/explain_deciding_replay.hpp"

#include "sdg/defs/def4_almost_parallel.hpp"
#include "sdg/defs/def5_optimal_triangulation.hpp"
#include "sdg/exact/angle_sum.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/rules/rule05_path_connection.hpp"
#include "sdg/rules/rule07_search_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <string>

namespace sdg::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

double length(const Point3& a, const Point3& b) { return std::sqrt(squared_distance(a, b).get_d()); }

double degrees_between(const Vector3& u, const Vector3& v) {
  const double ux = u.x.get_d(), uy = u.y.get_d(), uz = u.z.get_d();
  const double vx = v.x.get_d(), vy = v.y.get_d(), vz = v.z.get_d();
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz) * 180 / kPi;
}

bool has_prefix(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The reading NAME of the trace's rule set line; `legacy` when the trace has none (format 1).
std::string reading(const TraceIndex& index, const char* name, const char* legacy) {
  const auto& events = index.events();
  if (!events.empty() && events[0].readings.contains(name)) return events[0].readings[name].get<std::string>();
  return legacy;
}

bool disabled(const TraceIndex& index, const char* rule) {
  const auto& events = index.events();
  if (events.empty() || events[0].rule != "rule_set") return false;
  const std::string& note = events[0].note;
  const auto without = note.find("without ");
  if (without == std::string::npos) return false;
  const std::string list = note.substr(without) + ",";
  return list.find(std::string(" ") + rule + ",") != std::string::npos;
}

// ---- Rule 5 -----------------------------------------------------------------

// The path ends of Step 5: the ends of every run of >= 2 consecutive edges of a
// path of Step 3 that survive in SDG(4) (step5_path_connection.cpp).
std::vector<PathEnd> path_ends_of(const TraceIndex& index) {
  const std::set<Edge>& sdg4 = index.stage_edges(4);
  std::vector<PathEnd> ends;
  for (std::size_t i : index.paths()) {
    const TraceEvent& f = index.events()[i];
    std::vector<std::size_t> v = f.candidate;
    const std::size_t m = v.size();
    if (m < 2) continue;
    auto alive = [&](std::size_t a, std::size_t b) { return sdg4.count(make_edge(v[a], v[b])) > 0; };
    if (f.note == "a closed path") {
      std::size_t cut = m;
      for (std::size_t k = 0; k < m && cut == m; ++k)
        if (!alive(k, (k + 1) % m)) cut = k;
      if (cut == m) continue;
      std::rotate(v.begin(), v.begin() + std::ptrdiff_t((cut + 1) % m), v.end());
    }
    std::vector<std::size_t> run{v[0]};
    auto flush = [&] {
      if (run.size() >= 3) {
        ends.push_back({run.front(), run[1]});
        ends.push_back({run.back(), run[run.size() - 2]});
      }
      run.clear();
    };
    for (std::size_t k = 0; k + 1 < m; ++k) {
      if (!alive(k, k + 1)) flush();
      run.push_back(v[k + 1]);
    }
    flush();
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

nlohmann::json length_number(const char* quantity, double value, std::vector<std::size_t> at, const char* relation,
                             const char* threshold, const Rational& factor, const char* reference,
                             double reference_value, bool decides) {
  return {{"quantity", quantity},
          {"value", value},
          {"at", std::move(at)},
          {"relation", relation},
          {"threshold", threshold},
          {"threshold_value", factor.get_d()},
          {"unit", "length"},
          {"reference", reference},
          {"reference_value", reference_value},
          {"limit", factor.get_d() * reference_value},
          {"decides", decides}};
}

// The pair of path ends a Step 5 event judged: Step 5 takes the pairs of ends
// at the candidate's two points that pass the length bound in (pair) order,
// one event each, so the k-th Step 5 event on the edge is the k-th such pair.
std::optional<std::pair<PathEnd, PathEnd>> judged_path_ends(const TraceEvent& e, const TraceIndex& index,
                                                            const std::vector<PathEnd>& ends,
                                                            const std::vector<Point3>& points, const Rule05& rule) {
  const Edge xz = make_edge(e.candidate[0], e.candidate[1]);
  std::size_t k = 0;
  bool found = false;
  for (std::size_t i : index.events_of_edge(xz)) {
    const TraceEvent& x = index.events()[i];
    if (x.step != 5) continue;
    if (x.line == e.line) {
      found = true;
      break;
    }
    ++k;
  }
  if (!found) return std::nullopt;
  std::vector<std::pair<PathEnd, PathEnd>> pairs;
  // The ends at x and at z (ends is sorted by point).
  auto at = [&](std::size_t v) {
    return std::equal_range(ends.begin(), ends.end(), PathEnd{v, 0},
                            [](const PathEnd& a, const PathEnd& b) { return a.point < b.point; });
  };
  const auto [x_begin, x_end] = at(xz.first);
  const auto [z_begin, z_end] = at(xz.second);
  for (auto p = x_begin; p != x_end; ++p)
    for (auto c = z_begin; c != z_end; ++c)
      if (rule05_length_holds(points, *p, *c, rule))
        pairs.push_back(*c < *p ? std::make_pair(*c, *p) : std::make_pair(*p, *c));
  std::sort(pairs.begin(), pairs.end());
  if (k >= pairs.size()) return std::nullopt;
  return pairs[k];
}

std::optional<nlohmann::json> rule05(const TraceEvent& e, const TraceIndex& index,
                                     const std::vector<PathEnd>& path_ends, const std::vector<Point3>& p,
                                     const Params& params) {
  if (e.candidate.size() != 2) return std::nullopt;
  const Rule05 rule(params);
  const auto ends = judged_path_ends(e, index, path_ends, p, rule);
  if (!ends) return std::nullopt;
  const auto& [x, z] = *ends;
  const double ex = length(p[x.point], p[x.inner]), ez = length(p[z.point], p[z.inner]);
  const bool holds = rule05_length_holds(p, x, z, rule);
  nlohmann::json length = length_number("connection_length", cli::length(p[x.point], p[z.point]), {x.point, z.point},
                                        holds ? "<=" : ">", "path_conn_factormax", params.path_conn_factormax,
                                        "longer_end_edge_length", std::max(ex, ez), true);
  length["end_edges"] = {{x.point, x.inner}, {z.point, z.inner}};
  if (e.witness_kind.empty()) {
    if (holds) length["decides"] = false;  // the bound holds: this is not what refused it
    length["relation"] = ">";
    return length;
  }
  if (e.witness_kind != "edge" || e.witness.size() != 2) return std::nullopt;
  // Definition 2 failed at the witness end edge xy; the angle at x decides.
  const std::size_t wx = e.witness[0], wy = e.witness[1], other = wx == x.point ? z.point : x.point;
  if (p[wy] == p[wx] || p[other] == p[wx]) return std::nullopt;
  const bool fails = !path_angle_holds(p[wy], p[wx], p[other], Def2(params));
  nlohmann::json d = {{"quantity", "path_angle"},
                      {"value", degrees_between(p[wy] - p[wx], p[other] - p[wx])},
                      {"at", {wx}},
                      {"relation", "<"},
                      {"threshold", "path_classifier_anglemin"},
                      {"threshold_value", params.path_classifier_anglemin.get_d()},
                      {"decides", fails}};
  length["decides"] = holds;
  length["relation"] = "<=";
  length["label"] = holds ? "the length bound held" : "the length bound fails too";
  d["other_condition"] = length;
  return d;
}

// ---- Rule 7 -----------------------------------------------------------------

// The smallest angle between v and the line of ab, in degrees (display).
double arc(const Vector3& v, const Vector3& ab) {
  const double alpha = degrees_between(v, ab);
  return std::min(alpha, 180 - alpha);
}

std::optional<nlohmann::json> rule07(const TraceEvent& e, const TraceIndex& index, const std::vector<Point3>& p,
                                     const Params& params) {
  if (e.candidate.size() != 2) return std::nullopt;
  const std::size_t a = e.candidate[0], b = e.candidate[1];
  const bool search_space = !disabled(index, "rule07");
  const bool parallel_first = reading(index, "step6_partner", "nearest_associated") == "nearest_associated";
  const Rule07 rule(params);
  const Def4 def4(params);
  const Vector3 ab = p[b] - p[a];
  const double max_line_angle = params.almost_parallel_classifier_anglemax.get_d();
  const Vector3 ab_sum{p[a].x + p[b].x, p[a].y + p[b].y, p[a].z + p[b].z};
  // The nearest edge of SDG(5) that the search would have taken but for the
  // condition that failed: without a common point, and, when Definition 4 is
  // asked first, almost parallel.
  std::optional<Edge> nearest;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (const Edge& f : index.stage_edges(5)) {
    if (f.first == a || f.first == b || f.second == a || f.second == b) continue;
    if (parallel_first) {
      // Definition 4 in doubles first; exactly only near its bound.
      const double line = arc(p[f.second] - p[f.first], ab);
      if (line > max_line_angle + 1e-6) continue;
      if (line > max_line_angle - 1e-6 && !almost_parallel(ab, p[f.second] - p[f.first], def4)) continue;
    }
    const Vector3 v{p[f.first].x + p[f.second].x - ab_sum.x, p[f.first].y + p[f.second].y - ab_sum.y,
                    p[f.first].z + p[f.second].z - ab_sum.z};
    const double distance = std::sqrt(squared_length(v).get_d()) / 2;
    if (distance < nearest_distance) nearest_distance = distance, nearest = f;
  }
  if (!nearest || !search_space) return std::nullopt;
  const EdgeKey e1{nearest->first, nearest->second};
  const Vector3 v{p[e1.first].x + p[e1.second].x - ab_sum.x, p[e1.first].y + p[e1.second].y - ab_sum.y,
                  p[e1.first].z + p[e1.second].z - ab_sum.z};
  if (is_zero(v)) return std::nullopt;
  const bool decides = !in_search_space(p, {a, b}, e1, rule);
  nlohmann::json d = {{"quantity", "search_space_arc"},
                      {"value", arc(v, ab)},
                      {"at", {e1.first, e1.second}},
                      {"relation", "<"},
                      {"threshold", "search_space_anglemin"},
                      {"threshold_value", params.search_space_anglemin.get_d()},
                      {"decides", decides},
                      {"midpoint_distance", nearest_distance},
                      {"nearest_edge_kind", parallel_first ? "nearest almost parallel edge" : "nearest edge"}};
  return d;
}

// ---- Rule 14 ----------------------------------------------------------------

double sum_degrees(const std::vector<const ExactAngle*>& angles) {
  double lo = 0, hi = 0;
  enclose_angle_sum(angles, lo, hi);
  return (lo + hi) / 2 * 180 / kPi;
}

std::optional<nlohmann::json> rule14(const TraceEvent& e, const TraceIndex& index, const std::vector<Point3>& p,
                                     const std::vector<std::vector<std::size_t>>& sdg6, const TriangleIntersection& test) {
  if (e.candidate.size() != 3 || e.witness_kind != "point" || e.witness.size() != 1) return std::nullopt;
  const std::size_t w = e.witness[0];
  std::vector<std::size_t> others;
  for (std::size_t v : e.candidate)
    if (v != w) others.push_back(v);
  if (others.size() != 2) return std::nullopt;
  // N(w) and the faces at w when the pair was taken: SDG(6), the closing
  // edges and faces of the insertions before it (each has w as a corner),
  // and the candidate's corners.
  std::set<std::size_t> neighbours(others.begin(), others.end());
  neighbours.insert(sdg6[w].begin(), sdg6[w].end());
  std::vector<EdgeKey> kept;
  for (const Triangle& t : index.inserted_faces_at(w)) {
    const TraceEvent& x = index.events()[index.inserted_faces().at(t)];
    if (x.line >= e.line) continue;
    const std::size_t c1 = x.candidate[1], c2 = x.candidate[2];
    if (c1 == w || c2 == w) neighbours.insert(c1 == w ? c2 : c1);
    std::vector<std::size_t> o;
    for (std::size_t v : t)
      if (v != w) o.push_back(v);
    kept.push_back(edge_key(o[0], o[1]));
  }
  const std::vector<std::size_t> n(neighbours.begin(), neighbours.end());
  // Under def5_completion = admitted_triangles the trace names the triangles
  // the completions left out (those Step 7's rules before Rule 14 refused then).
  std::vector<EdgeKey> excluded;
  for (const std::vector<std::size_t>& xy : e.def5_excluded)
    if (xy.size() == 2) excluded.push_back(edge_key(xy[0], xy[1]));
  const EnclosedPoints enclosed(p);
  TriangulationAroundPoint fan(enclosed, w, n, test);
  fan.set_excluded(excluded);
  fan.set_kept(kept);
  const std::vector<const ExactAngle*> optimum = fan.optimum();
  nlohmann::json d = {{"quantity", "def5_sum_with_candidate"},
                      {"at", {w}},
                      {"relation", "<"},
                      {"threshold", "def5_optimal_sum"},
                      {"threshold_value", sum_degrees(optimum)},
                      {"threshold_is_parameter", false},
                      {"kept_faces", kept.size()},
                      {"neighbours", n.size()}};
  if (!excluded.empty()) d["excluded_triangles"] = excluded.size();
  // Is the candidate admissible (def5_optimal_triangulation.hpp)?
  const EdgeKey xy = edge_key(others[0], others[1]);
  std::string reason;
  std::size_t at_x = 0, at_y = 0;
  for (const EdgeKey& k : kept) {
    if (k == xy) reason = "it is already a face at " + std::to_string(w);
    at_x += k.first == xy.first || k.second == xy.first;
    at_y += k.first == xy.second || k.second == xy.second;
  }
  if (reason.empty() && collinear(p[w], p[xy.first], p[xy.second])) reason = "it is degenerate";
  if (reason.empty() && (at_x >= 2 || at_y >= 2))
    reason = "the edge " + std::to_string(w) + "–" + std::to_string(at_x >= 2 ? xy.first : xy.second) +
             " has two faces already";
  for (const EdgeKey& k : kept)
    if (reason.empty() && test.intersect(canonical_face(w, xy.first, xy.second), canonical_face(w, k.first, k.second)))
      reason = "it intersects the face " + std::to_string(w) + " " + std::to_string(k.first) + " " +
               std::to_string(k.second);
  if (!reason.empty()) {
    d["admissible"] = false;
    d["reason"] = reason;
    return d;
  }
  std::vector<EdgeKey> with = kept;
  with.push_back(xy);
  TriangulationAroundPoint fan_with(enclosed, w, n, test);
  fan_with.set_excluded(excluded);
  fan_with.set_kept(with);
  const std::vector<const ExactAngle*> best_with = fan_with.optimum();
  d["admissible"] = true;
  d["value"] = sum_degrees(best_with);
  d["decides"] = compare_angle_sums(best_with, optimum) == CGAL::SMALLER;
  return d;
}

}  // namespace

RunReplay::RunReplay(const TraceIndex& index, const std::vector<Point3>& points, Params params)
    : index_(index), points_(points), params_(std::move(params)) {}

const std::vector<PathEnd>& RunReplay::path_ends() const {
  if (!path_ends_) path_ends_ = path_ends_of(index_);
  return *path_ends_;
}

std::optional<nlohmann::json> RunReplay::deciding_number(const TraceEvent& e) const {
  if (e.accepted) return std::nullopt;
  for (std::size_t i : e.candidate)
    if (i >= points_.size()) return std::nullopt;
  for (std::size_t i : e.witness)
    if (i >= points_.size()) return std::nullopt;
  if (e.step == 5 && has_prefix(e.rule, "rule05")) return rule05(e, index_, path_ends(), points_, params_);
  if (e.step == 6 && has_prefix(e.rule, "rule07")) return rule07(e, index_, points_, params_);
  if (e.step == 7 && has_prefix(e.rule, "rule14")) {
    if (!sdg6_) {
      sdg6_.emplace(points_.size());
      for (const Edge& f : index_.stage_edges(6))
        if (f.second < points_.size()) (*sdg6_)[f.first].push_back(f.second), (*sdg6_)[f.second].push_back(f.first);
      intersection_ = std::make_unique<TriangleIntersection>(points_);
    }
    return rule14(e, index_, points_, *sdg6_, *intersection_);
  }
  return std::nullopt;
}

}  // namespace sdg::cli
