#include "cli/explain_chain.hpp"

#include <cstdio>
#include <map>

namespace sdg::cli {
namespace {

constexpr std::size_t kListed = 8;  // events listed per kind (all are counted)

nlohmann::json with_sentence(const TraceEvent& e) {
  nlohmann::json j = to_json(e);
  j["sentence"] = event_sentence(e);
  return j;
}

std::string edge_text(const Edge& e) { return std::to_string(e.first) + "–" + std::to_string(e.second); }

// The edges e and e1 of a Step 6 note "quadrilateral of e = [a,b] and e1 = [c,d]...".
bool quadrilateral_of(const std::string& note, Edge& e, Edge& e1) {
  unsigned long a, b, c, d;
  if (std::sscanf(note.c_str(), "quadrilateral of e = [%lu,%lu] and e1 = [%lu,%lu]", &a, &b, &c, &d) != 4) return false;
  e = make_edge(a, b), e1 = make_edge(c, d);
  return true;
}

}  // namespace

nlohmann::json missing_edge_chain(const TraceIndex& index, const Edge& x) {
  const auto& events = index.events();
  nlohmann::json chain = {{"edge", {x.first, x.second}},
                          {"steps1_6", nlohmann::json::array()},
                          {"step6_quadrilaterals", nlohmann::json::array()},
                          {"step7_closing", nlohmann::json::array()}};
  std::vector<std::string> why;
  std::size_t kruskal = 0;
  for (std::size_t i : index.events_of_edge(x)) {
    const TraceEvent& d = events[i];
    if (d.step > 6) continue;
    if (d.step == 1 && !d.accepted) {
      ++kruskal;
      continue;
    }
    chain["steps1_6"].push_back(with_sentence(d));
    if (d.step == 4 && !d.accepted)
      why.push_back("deleted in Step 4 by " + rule_name(d.rule) + " [trace line " + std::to_string(d.line) + "]");
    else if (!d.accepted)
      why.push_back("refused in Step " + std::to_string(d.step) + " by " + rule_name(d.rule) + " [trace line " +
                    std::to_string(d.line) + "]");
  }
  if (chain["steps1_6"].empty() && kruskal)
    for (std::size_t i : index.events_of_edge(x))
      if (events[i].step == 1) chain["steps1_6"].push_back(with_sentence(events[i]));
  // Step 6: quadrilaterals with x as a side (one end on e, the other on e1) refused at another side.
  for (const TraceEvent& d : events) {
    Edge e, e1;
    if (d.step != 6 || d.accepted || d.candidate.size() != 2 || !quadrilateral_of(d.note, e, e1)) continue;
    const Edge refused_side = make_edge(d.candidate[0], d.candidate[1]);
    if (refused_side == x) continue;  // its own refusal, listed above
    // The sides pair the ends of e with those of e1; the other side is the
    // pair of ends that the refused side leaves.
    auto on = [](std::size_t v, const Edge& f) { return v == f.first || v == f.second; };
    const bool disjoint = !on(x.first, refused_side) && !on(x.second, refused_side);
    const bool side = disjoint && ((on(x.first, e) && on(x.second, e1)) || (on(x.second, e) && on(x.first, e1)));
    if (!side) continue;
    if (chain["step6_quadrilaterals"].size() < kListed) chain["step6_quadrilaterals"].push_back(with_sentence(d));
    why.push_back("a side of the Step 6 quadrilateral of " + edge_text(e) + " and " + edge_text(e1) +
                  ", whose other side " + edge_text(refused_side) + " " + rule_name(d.rule) +
                  " refused [trace line " + std::to_string(d.line) + "]");
  }
  // Step 7: the pairs (p; a, b) with closing edge ab = x, refused.
  std::map<std::string, std::size_t> refused;
  for (std::size_t i : index.step7_events_at_edge(x)) {
    const TraceEvent& d = events[i];
    if (d.accepted || d.candidate.size() != 3 || make_edge(d.candidate[1], d.candidate[2]) != x) continue;
    if (chain["step7_closing"].size() < kListed) chain["step7_closing"].push_back(with_sentence(d));
    ++refused[rule_name(d.rule)];
  }
  chain["step7_closing_refused"] = refused;
  if (!refused.empty()) {
    std::string s = "the Step 7 edge pairs that would have closed it were refused:";
    for (const auto& [rule, n] : refused) s += " " + rule + " ×" + std::to_string(n);
    why.push_back(s);
  }
  std::string summary = edge_text(x) + ": ";
  if (why.empty())
    summary += chain["steps1_6"].empty()
                   ? "no decision of any step proposed it"
                   : "not in the EMST (it closes a cycle of shorter edges) and no later step proposed it";
  for (std::size_t k = 0; k < why.size(); ++k) summary += (k ? "; " : "") + why[k];
  chain["summary"] = summary;
  return chain;
}

nlohmann::json never_considered_chain(const TraceIndex& index, const Triangle& t) {
  nlohmann::json chains = nlohmann::json::array();
  if (!index.events_of_triangle(t).empty() || index.inserted_faces().count(t)) return chains;
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t u = t[(k + 1) % 3], v = t[(k + 2) % 3], w = t[k];
    const Edge e = make_edge(u, v);
    if (index.stage_edges(7).count(e)) continue;
    nlohmann::json chain = missing_edge_chain(index, e);
    // The pair at w would close uv; it needs wu and wv.
    for (std::size_t x : {u, v})
      if (!index.stage_edges(7).count(make_edge(w, x)))
        chain["summary"] = chain["summary"].get<std::string>() + "; the edge pair at " + std::to_string(w) +
                           " that would close it needs " + edge_text(make_edge(w, x)) + ", missing too";
    chains.push_back(chain);
  }
  return chains;
}

}  // namespace sdg::cli
