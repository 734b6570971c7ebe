#include "cli/explain_sentence.hpp"

#include <cmath>
#include <cstdio>

namespace sdg::cli {
namespace {

double value(const TraceEvent& e, const char* name) {
  return e.values.contains(name) ? e.values[name].get<double>() : std::nan("");
}

}  // namespace

std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string count_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", v);
  return buffer;
}

std::string join_indices(const std::vector<std::size_t>& v, const char* sep, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < v.size() && i < limit; ++i) out += (i ? sep : "") + std::to_string(v[i]);
  if (v.size() > limit) out += std::string(sep) + "… (" + std::to_string(v.size()) + " in all)";
  return out;
}

std::string event_sentence(const TraceEvent& e) {
  std::string s = "Step " + std::to_string(e.step) + ", " + rule_name(e.rule) + ": ";
  const auto& c = e.candidate;
  if (e.step == 7 && c.size() == 3) {
    s += (e.accepted ? "inserted face " : "refused the edge pair at ") +
         (e.accepted ? join_indices(c, " ") : std::to_string(c[0]) + " (" + std::to_string(c[0]) + "–" + std::to_string(c[1]) +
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
    s += (e.accepted ? "found " : "rejected ") + std::string(e.rule == "def2_path" ? "path " : "cycle ") + join_indices(c, " ");
  } else {
    s += e.accepted ? "done" : "rejected";
  }
  if (!e.witness_kind.empty()) {
    s += "; witness " + e.witness_kind;
    if (e.witness_kind == "rings") s += " (" + std::to_string(e.witness.size()) + " points)";
    else if (!e.witness.empty()) s += " " + join_indices(e.witness, e.witness_kind == "point" ? " " : "–");
  }
  bool numbers = true;
  if (e.rule.rfind("rule03", 0) == 0 && e.values.contains("limit")) {
    s += "; |ab| = " + number_text(value(e, "length")) + " > " + number_text(value(e, "clustering_factormax")) + " × " +
         number_text(value(e, "nbhd_average_length")) + " = " + number_text(value(e, "limit")) +
         " (clustering_factormax × the average length of the " + count_text(value(e, "nbhd_edges")) +
         " edges of Nbhd(witness))";
  } else if (e.rule.rfind("rule04", 0) == 0 && e.values.contains("centroid_distance")) {
    s += "; the centroid connection makes " + number_text(value(e, "angle_to_normal1")) + "° and " +
         number_text(value(e, "angle_to_normal2")) + "° with the ring normals (both > " +
         number_text(value(e, "almost_perpendicular_classifier_anglemin")) + "°, Definition 3) and its length " +
         number_text(value(e, "centroid_distance")) + " exceeds the smallest ring distance " +
         number_text(value(e, "smallest_ring_distance"));
  } else if (e.step == 7 && e.values.contains("rank")) {
    s += "; angle " + number_text(value(e, "angle")) + "° at " + std::to_string(c[0]) + ", rank " +
         count_text(value(e, "rank")) + " in the queue";
    if (e.values.contains("face")) s += ", face number " + count_text(value(e, "face"));
  } else {
    numbers = false;
    for (const auto& [name, v] : e.values.items()) s += "; " + name + " = " + number_text(v.get<double>());
  }
  if (!e.note.empty() && !(numbers && e.step == 4)) s += " (" + e.note + ")";
  return s;
}

}  // namespace sdg::cli
