#include "cli/explain_story.hpp"

#include <sstream>

namespace sdg::cli {

std::string story_text(const nlohmann::json& s) {
  std::ostringstream out;
  auto sentences = [&](const std::string& title, const nlohmann::json& list, const char* indent = "  ") {
    if (list.empty()) return;
    out << title << ":\n";
    for (const auto& e : list) out << indent << "[trace line " << e["line"].get<std::size_t>() << "] " << e["sentence"].get<std::string>() << '\n';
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
      out << "  " << f["kind"].get<std::string>() << " (Step 3, trace line " << f["line"] << "): " << join_indices(v, " ", 40) << '\n';
    }
    if (s.contains("refused_rings")) sentences("cycles through this edge that Definition 1 refused", s["refused_rings"]);
    sentences("Step 7 edge pairs with this edge", s["step7"]);
    sentences("decisions where this edge was the witness", s["witness_for"]);
  } else if (kind == "face") {
    out << "face " << s["face"][0] << ' ' << s["face"][1] << ' ' << s["face"][2] << ": " << s["summary"].get<std::string>() << '\n';
    for (const auto& e : s["edges"])
      out << "  edge " << e["edge"][0] << "–" << e["edge"][1] << ": " << (e["in_sdg6"].get<bool>() ? "in" : "not in")
          << " SDG(6)" << (e["in_final_graph"].get<bool>() ? ", in the final graph" : "") << '\n';
    sentences("its edge pairs in Step 7 (queue order)", s["pairs"]);
    if (s.contains("chain"))
      for (const auto& c : s["chain"]) {
        out << "why edge " << c["edge"][0] << "–" << c["edge"][1] << " never appeared:\n";
        out << "  " << c["summary"].get<std::string>() << '\n';
        sentences("  its decisions in Steps 1–6", c["steps1_6"], "    ");
        sentences("  Step 6 quadrilaterals it was a side of, refused at their other side", c["step6_quadrilaterals"], "    ");
        sentences("  Step 7 edge pairs that would have closed it", c["step7_closing"], "    ");
      }
  } else {
    out << "point " << s["point"] << ": " << s["summary"].get<std::string>() << '\n';
    out << "degree:";
    for (const auto& [k, d] : s["degree"].items()) out << ' ' << k << ' ' << d;
    out << '\n';
    sentences("decisions on its edges (Steps 1–6)", s["events"]);
    for (const auto& r : s["rings"]) out << "  ring: " << join_indices(r.get<std::vector<std::size_t>>(), " ", 40) << '\n';
    for (const auto& r : s["paths"]) out << "  path: " << join_indices(r.get<std::vector<std::size_t>>(), " ", 40) << '\n';
    if (!s["faces"].empty()) {
      out << "final faces (Step 7):\n";
      for (const auto& f : s["faces"])
        out << "  " << f["face"][0] << ' ' << f["face"][1] << ' ' << f["face"][2] << " (face number "
            << count_text(f["number"].get<double>()) << ", rank " << count_text(f["rank"].get<double>()) << ")\n";
    }
  }
  return out.str();
}

}  // namespace sdg::cli
