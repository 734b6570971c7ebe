#include "cli/explain_deciding.hpp"


#include "sdg/defs/def1_ring.hpp"
#include "sdg/defs/def2_path.hpp"
#include "sdg/defs/def4_almost_parallel.hpp"
#include "sdg/exact/angle_predicates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

namespace sdg::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The angle between two exact non-zero vectors in degrees (display only:
// atan2 of |u × v| and u · v in doubles of the exact vectors).
double degrees_between(const Vector3& u, const Vector3& v) {
  const double ux = u.x.get_d(), uy = u.y.get_d(), uz = u.z.get_d();
  const double vx = v.x.get_d(), vy = v.y.get_d(), vz = v.z.get_d();
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz) * 180 / kPi;
}

// The interior dihedral angle at ab between abc and abd (angle_predicates.hpp), in degrees.
double dihedral_degrees(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return degrees_between(cross(b - a, c - a), cross(b - a, d - a));
}

bool has_prefix(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The new edge ab a refusal judged: the candidate edge, or a Step 7 pair's closing edge.
std::optional<std::array<std::size_t, 2>> judged_edge(const TraceEvent& e) {
  if (e.candidate.size() == 2) return std::array<std::size_t, 2>{e.candidate[0], e.candidate[1]};
  if (e.candidate.size() == 3) return std::array<std::size_t, 2>{e.candidate[1], e.candidate[2]};
  return std::nullopt;
}

nlohmann::json number(const char* quantity, double value, std::vector<std::size_t> at, const char* relation,
                      const char* threshold, const Rational& threshold_value, bool decides) {
  return {{"quantity", quantity},   {"value", value},
          {"at", std::move(at)},    {"relation", relation},
          {"threshold", threshold}, {"threshold_value", threshold_value.get_d()},
          {"decides", decides}};
}

// Rule 1: ab against the witness edge cd; the smaller of the two plane angles decides.
std::optional<nlohmann::json> rule01(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  const auto ab = judged_edge(e);
  if (!ab || e.witness_kind != "edge" || e.witness.size() != 2) return std::nullopt;
  const Point3 &a = p[(*ab)[0]], &b = p[(*ab)[1]], &c = p[e.witness[0]], &d = p[e.witness[1]];
  if (collinear(a, b, c) || collinear(a, b, d) || collinear(c, d, a) || collinear(c, d, b))
    return std::nullopt;  // collinear overlapping edges: no plane angle, the rule refuses them outright
  const AngleThreshold flat(Rational(180) - params.edge_overlay_anglemin);
  const double at_ab = 180 - dihedral_degrees(a, b, c, d), at_cd = 180 - dihedral_degrees(c, d, a, b);
  const bool ab_first = at_ab <= at_cd;
  const bool decides = compare_dihedral_angle(a, b, c, d, flat) == CGAL::LARGER ||
                       compare_dihedral_angle(c, d, a, b, flat) == CGAL::LARGER;
  return number("overlay_plane_angle", ab_first ? at_ab : at_cd,
                ab_first ? std::vector<std::size_t>{(*ab)[0], (*ab)[1]} : e.witness, "<", "edge_overlay_anglemin",
                params.edge_overlay_anglemin, decides);
}

// Rule 2: ab and the witness point q; the smaller angle at a or at b in abq decides.
std::optional<nlohmann::json> rule02(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  const auto ab = judged_edge(e);
  if (!ab || e.witness_kind != "point" || e.witness.size() != 1) return std::nullopt;
  const std::size_t ia = (*ab)[0], ib = (*ab)[1], iq = e.witness[0];
  const Point3 &a = p[ia], &b = p[ib], &q = p[iq];
  if (q == a || q == b) return std::nullopt;
  const double at_a = degrees_between(b - a, q - a), at_b = degrees_between(a - b, q - b);
  const AngleThreshold thin(params.thin_triangle_anglemin);
  const bool decides = compare_angle(b - a, q - a, thin) == CGAL::SMALLER ||
                       compare_angle(a - b, q - b, thin) == CGAL::SMALLER;
  return number("thin_angle", std::min(at_a, at_b), {at_a <= at_b ? ia : ib}, "<", "thin_triangle_anglemin",
                params.thin_triangle_anglemin, decides);
}

// Rule 5, "Definition 2 fails at the witness end edge": the connection e = xz
// and the end edge xy of the path at x; their angle at x decides.
std::optional<nlohmann::json> rule05(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 2 || e.witness_kind != "edge" || e.witness.size() != 2) return std::nullopt;
  const std::size_t x = e.witness[0], y = e.witness[1];
  if (x != e.candidate[0] && x != e.candidate[1]) return std::nullopt;
  const std::size_t z = x == e.candidate[0] ? e.candidate[1] : e.candidate[0];
  if (p[y] == p[x] || p[z] == p[x]) return std::nullopt;
  const bool decides = !path_angle_holds(p[y], p[x], p[z], Def2(params));
  return number("path_angle", degrees_between(p[y] - p[x], p[z] - p[x]), {x}, "<", "path_classifier_anglemin",
                params.path_classifier_anglemin, decides);
}

// Rule 6: the new edge xy and the witness edge xw at its end point x; their
// angle at x decides.
std::optional<nlohmann::json> rule06(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 2 || e.witness_kind != "edge" || e.witness.size() != 2) return std::nullopt;
  const auto& c = e.candidate;
  const auto& w = e.witness;
  std::size_t x, y, z;
  if (w[0] == c[0] || w[0] == c[1]) x = w[0], z = w[1];
  else if (w[1] == c[0] || w[1] == c[1]) x = w[1], z = w[0];
  else return std::nullopt;
  y = x == c[0] ? c[1] : c[0];
  if (p[y] == p[x] || p[z] == p[x]) return std::nullopt;
  const bool decides = compare_angle_at(p[x], p[y], p[z], AngleThreshold(params.quadri_edge_anglemin)) == CGAL::SMALLER;
  return number("quadri_edge_angle", degrees_between(p[y] - p[x], p[z] - p[x]), {x}, "<", "quadri_edge_anglemin",
                params.quadri_edge_anglemin, decides);
}

// Definition 4 in Step 6: e and the nearest edge e1 of its search space; the
// smaller angle between their lines, not below the bound, decides that e1 is
// not almost parallel.
std::optional<nlohmann::json> def4(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 2 || e.witness_kind != "edge" || e.witness.size() != 2) return std::nullopt;
  const Vector3 u = p[e.candidate[1]] - p[e.candidate[0]], v = p[e.witness[1]] - p[e.witness[0]];
  if (is_zero(u) || is_zero(v)) return std::nullopt;
  const double alpha = degrees_between(u, v);
  const bool decides = !almost_parallel(u, v, Def4(params));
  return number("line_angle", std::min(alpha, 180 - alpha), e.witness, ">=", "almost_parallel_classifier_anglemax",
                params.almost_parallel_classifier_anglemax, decides);
}

// Definition 1 in Step 3: the cycle and the condition the note names; the
// first vertex (condition 1) or the first three consecutive edges (condition
// 4) where it fails, or the mean deviation of the triangle normals
// (condition 2). Condition 3 (projected edges meet) has no number.
std::optional<nlohmann::json> def1(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  const auto& c = e.candidate;
  const std::size_t m = c.size();
  if (m < 3 || e.note.rfind("condition ", 0) != 0) return std::nullopt;
  const int condition = std::atoi(e.note.c_str() + 10);
  auto at = [&](std::size_t i) -> const Point3& { return p[c[i % m]]; };
  const Def1 def(params);
  const bool decides = check_ring(p, c, def).failed_condition == condition;
  if (condition == 1) {
    for (std::size_t i = 0; i < m; ++i)
      if (!ring_angle_holds(at(i + m - 1), at(i), at(i + 1), def)) {
        if (at(i + m - 1) == at(i) || at(i + 1) == at(i)) return std::nullopt;
        return number("ring_angle", degrees_between(at(i + m - 1) - at(i), at(i + 1) - at(i)), {c[i]}, "<",
                      "ring_classifier_anglemin", params.ring_classifier_anglemin, decides);
      }
  } else if (condition == 2) {
    Point3 g{0, 0, 0};
    for (std::size_t i = 0; i < m; ++i) g = {g.x + at(i).x, g.y + at(i).y, g.z + at(i).z};
    g = {g.x / Rational(long(m)), g.y / Rational(long(m)), g.z / Rational(long(m))};
    std::vector<Vector3> normals;
    Vector3 n{0, 0, 0};
    for (std::size_t i = 0; i < m; ++i) normals.push_back(cross(at(i) - g, at(i + 1) - g)), n = n + normals.back();
    if (is_zero(n)) return std::nullopt;  // no tangent plane: nothing to compare
    double sum = 0;
    for (const Vector3& t : normals) {
      if (is_zero(t)) { sum += 1; continue; }
      const double cosine = std::cos(degrees_between(t, n) * kPi / 180);
      sum += 1 - (cosine < 0 ? -1 : 1) * cosine * cosine;
    }
    nlohmann::json d = number("normal_deviation_mean", 100 * sum / double(m), c, ">",
                              "ring_classifier_percentagemax", params.ring_classifier_percentagemax, decides);
    d["unit"] = "percent";
    return d;
  } else if (condition == 4) {
    for (std::size_t i = 0; i < m; ++i)
      if (!ring_turn_holds(at(i), at(i + 1), at(i + 2), at(i + 3))) {
        const Vector3 e1 = at(i + 1) - at(i), e2 = at(i + 2) - at(i + 1), e3 = at(i + 3) - at(i + 2);
        const Vector3 n12 = cross(e1, e2), n13 = cross(e1, e3);
        // A zero cross product has no orientation: 90°, the condition fails.
        const double angle = is_zero(n12) || is_zero(n13) ? 90 : degrees_between(n12, n13);
        nlohmann::json d = number("turn_normal_angle", angle, {c[i], c[(i + 1) % m], c[(i + 2) % m], c[(i + 3) % m]},
                                  ">=", "right_angle", Rational(90), decides);
        return d;
      }
  }
  return std::nullopt;
}

// Rule 11: the triangle abc and the witness point q over it; the smallest
// interior dihedral angle at an edge xy between xyz and xyq decides (q on an
// edge: 0°).
std::optional<nlohmann::json> rule11(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 3 || e.witness_kind != "point" || e.witness.size() != 1) return std::nullopt;
  const auto& t = e.candidate;
  const Point3& q = p[e.witness[0]];
  const AngleThreshold overlay(params.overlay_anglemin);
  double smallest = 360;
  std::vector<std::size_t> at;
  bool decides = false;
  for (int k = 0; k < 3; ++k) {
    const Point3 &x = p[t[k]], &y = p[t[(k + 1) % 3]], &z = p[t[(k + 2) % 3]];
    if (collinear(x, y, z)) return std::nullopt;
    const bool on_edge = collinear(x, y, q);
    const double angle = on_edge ? 0 : dihedral_degrees(x, y, z, q);
    decides = decides || on_edge || compare_dihedral_angle(x, y, z, q, overlay) != CGAL::LARGER;
    if (angle < smallest) smallest = angle, at = {t[k], t[(k + 1) % 3]};
  }
  return number("overlay_dihedral", smallest, at, "<=", "overlay_anglemin", params.overlay_anglemin, decides);
}

// Rule 12: the candidate face and the witness face at their common edge xy;
// the interior dihedral angle there (a fold-over: near 0°) decides.
std::optional<nlohmann::json> rule12(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 3 || e.witness_kind != "face" || e.witness.size() != 3) return std::nullopt;
  std::vector<std::size_t> shared;
  std::size_t z = 0, w = 0;
  for (std::size_t i : e.candidate)
    if (std::count(e.witness.begin(), e.witness.end(), i)) shared.push_back(i); else z = i;
  for (std::size_t i : e.witness)
    if (!std::count(e.candidate.begin(), e.candidate.end(), i)) w = i;
  if (shared.size() != 2) return std::nullopt;
  const Point3 &x = p[shared[0]], &y = p[shared[1]];
  if (collinear(x, y, p[z]) || collinear(x, y, p[w])) return std::nullopt;
  const bool decides =
      compare_dihedral_angle(x, y, p[z], p[w], AngleThreshold(params.facepair_anglemin)) == CGAL::SMALLER;
  return number("fold_dihedral", dihedral_degrees(x, y, p[z], p[w]), {std::min(shared[0], shared[1]),
                std::max(shared[0], shared[1])}, "<", "facepair_anglemin", params.facepair_anglemin, decides);
}

// Rule 13: the edge pair pa, pb of a Step 7 candidate [p, a, b]; its angle at p decides.
std::optional<nlohmann::json> rule13(const TraceEvent& e, const std::vector<Point3>& p, const Params& params) {
  if (e.candidate.size() != 3) return std::nullopt;
  const Point3 &q = p[e.candidate[0]], &a = p[e.candidate[1]], &b = p[e.candidate[2]];
  if (a == q || b == q) return std::nullopt;
  const bool decides = compare_angle_at(q, a, b, AngleThreshold(params.edgepair_anglemax)) == CGAL::LARGER;
  return number("edge_pair_angle", degrees_between(a - q, b - q), {e.candidate[0]}, ">", "edgepair_anglemax",
                params.edgepair_anglemax, decides);
}

// Two decimals (three below 10°), more when a value beside its threshold
// would print as the threshold; 0 for exactly 0.
std::string degrees_text(double v, double threshold) {
  if (v == 0) return "0";
  char buffer[40];
  for (int decimals = std::fabs(v) < 10 ? 3 : 2; decimals <= 12; ++decimals) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    char other[40];
    std::snprintf(other, sizeof other, "%.*f", decimals, threshold);
    if (v == threshold || std::string(buffer) != other) break;
  }
  return buffer;
}

std::string threshold_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

}  // namespace

std::optional<nlohmann::json> deciding_number(const TraceEvent& e, const std::vector<Point3>& points,
                                              const Params& params) {
  if (e.accepted) return std::nullopt;
  for (std::size_t i : e.candidate)
    if (i >= points.size()) return std::nullopt;
  for (std::size_t i : e.witness)
    if (i >= points.size()) return std::nullopt;
  if (has_prefix(e.rule, "rule01")) return rule01(e, points, params);
  if (has_prefix(e.rule, "rule02")) return rule02(e, points, params);
  if (has_prefix(e.rule, "rule05")) return rule05(e, points, params);
  if (has_prefix(e.rule, "rule06")) return rule06(e, points, params);
  if (e.rule == "def4") return def4(e, points, params);
  if (e.rule == "def1_ring") return def1(e, points, params);
  if (has_prefix(e.rule, "rule11")) return rule11(e, points, params);
  if (has_prefix(e.rule, "rule12")) return rule12(e, points, params);
  if (has_prefix(e.rule, "rule13")) return rule13(e, points, params);
  return std::nullopt;
}

namespace {

std::string length_text(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

// "QUANTITY = X° at I–J REL Y° (PARAMETER)", or for a length against a factor
// times a reference length "QUANTITY = X at I–J REL F × R = L (PARAMETER × REFERENCE)".
std::string comparison_text(const nlohmann::json& d) {
  const double value = d["value"].get<double>(), threshold = d["threshold_value"].get<double>();
  const std::string unit = d.value("unit", "degrees");
  std::string at;
  for (std::size_t i : d["at"].get<std::vector<std::size_t>>()) at += (at.empty() ? "" : "–") + std::to_string(i);
  const std::string relation = d["relation"].get<std::string>(), name = d["threshold"].get<std::string>();
  const bool decides = d["decides"].get<bool>();
  std::string s = d["quantity"].get<std::string>() + " = ";
  std::string bound;
  if (unit == "length") {
    s += length_text(value);
    bound = threshold_text(threshold) + " × " + length_text(d["reference_value"].get<double>()) + " = " +
            length_text(d["limit"].get<double>()) + " (" + name + " × " + d["reference"].get<std::string>() + ")";
  } else if (unit == "percent") {
    s += length_text(value) + "%";
    bound = threshold_text(threshold) + "% (" + name + ")";
  } else {
    s += degrees_text(value, threshold) + "°";
    bound = (d.value("threshold_is_parameter", true) ? threshold_text(threshold) : degrees_text(threshold, value)) +
            "° (" + name + ")";
  }
  if (!decides) {
    bound.pop_back();
    bound += d.value("threshold_is_parameter", true)
                 ? " as given to explain: was the trace made with other parameters?)"
                 : ", recomputed from the trace: it disagrees with the refusal)";
  }
  s += " at " + at + " " + (decides ? "" : "not ") + relation + " " + bound;
  return s;
}

}  // namespace

std::string deciding_text(const nlohmann::json& d) {
  if (d.contains("reason"))  // no value: the candidate could not be in any completion
    return d["quantity"].get<std::string>() + ": none, no completion at " + std::to_string(d["at"][0].get<std::size_t>()) +
           " contains the candidate (" + d["reason"].get<std::string>() + "); " + d["threshold"].get<std::string>() +
           " = " + degrees_text(d["threshold_value"].get<double>(), 0) + "°";
  std::string s = comparison_text(d);
  if (d.contains("excluded_triangles"))
    s += " (completions without the " + std::to_string(d["excluded_triangles"].get<std::size_t>()) +
         " triangle(s) the rules before Rule 14 refused then)";
  if (d.contains("midpoint_distance"))
    s += " (" + d["nearest_edge_kind"].get<std::string>() + " without a common point, midpoint distance " +
         length_text(d["midpoint_distance"].get<double>()) + ")";
  if (d.contains("other_condition")) {
    const nlohmann::json& o = d["other_condition"];
    s += "; " + o["label"].get<std::string>() + ": " + comparison_text(o);
  }
  return s;
}

std::optional<nlohmann::json> DecidingNumbers::of(const TraceEvent& e) const {
  if (auto d = replay_.deciding_number(e)) return d;
  return deciding_number(e, points_, params_);
}

void DecidingNumbers::add_to_events(nlohmann::json& j) const {
  if (j.is_array()) {
    for (auto& x : j) add_to_events(x);
    return;
  }
  if (!j.is_object()) return;
  if (j.contains("line") && j["line"].is_number() && j.contains("sentence") && j["sentence"].is_string()) {
    const auto it = by_line_.find(j["line"].get<std::size_t>());
    if (it != by_line_.end())
      if (auto d = of(*it->second)) {
        j["sentence"] = j["sentence"].get<std::string>() + "; " + deciding_text(*d);
        j["deciding"] = *d;
      }
    return;
  }
  for (auto& [key, value] : j.items()) add_to_events(value);
}

DecidingNumbers::DecidingNumbers(const TraceIndex& index, const std::vector<Point3>& points, Params params)
    : replay_(index, points, params), points_(points), params_(std::move(params)) {
  for (const TraceEvent& e : index.events()) by_line_[e.line] = &e;
}

void DecidingNumbers::add_to(nlohmann::json& story) const { add_to_events(story); }

}  // namespace sdg::cli
