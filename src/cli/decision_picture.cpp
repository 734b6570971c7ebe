#include "cli/decision_picture.hpp"

#include "cli/explain_story.hpp"

#include <algorithm>
#include <regex>
#include <stdexcept>

namespace sdg::cli {
namespace {

std::vector<std::size_t> sorted(std::vector<std::size_t> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// Rule 4's witness lists the first ring's vertices, then the second's; the
// note gives the sizes ("rings 3 (12 points) and 5 (12 points): ...").
std::vector<std::vector<std::size_t>> split_rings(const TraceEvent& e) {
  static const std::regex sizes(R"(\((\d+) points\) and \d+ \((\d+) points\))");
  std::smatch m;
  std::size_t first = e.witness.size() / 2;
  if (std::regex_search(e.note, m, sizes)) first = std::stoul(m[1]);
  first = std::min(first, e.witness.size());
  return {{e.witness.begin(), e.witness.begin() + long(first)}, {e.witness.begin() + long(first), e.witness.end()}};
}

}  // namespace

std::vector<std::size_t> parse_element(const std::string& text) {
  std::vector<std::size_t> ids;
  std::string token;
  auto flush = [&] {
    if (token.empty() || token.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("'" + text + "': expected point indices such as 12, 12,40 or 1,2,3");
    ids.push_back(std::stoul(token));
    token.clear();
  };
  for (char c : text) {
    if (c == ',' || c == '-' || c == ' ') flush();
    else token += c;
  }
  flush();
  if (ids.size() > 3) throw std::invalid_argument("'" + text + "': at most three indices (a point, an edge, a face)");
  return ids;
}

const TraceEvent& find_decision(const std::vector<TraceEvent>& events, const std::string& spec) {
  if (spec.find_first_not_of("0123456789") == std::string::npos && !spec.empty()) {
    const std::size_t line = std::stoul(spec);
    for (const TraceEvent& e : events)
      if (e.line == line) return e;
    throw std::invalid_argument("--decision " + spec + ": the trace has no line " + spec);
  }
  const std::vector<std::size_t> element = sorted(parse_element(spec));
  const TraceEvent* refusal = nullptr;
  const TraceEvent* other = nullptr;
  for (const TraceEvent& e : events) {
    if (e.candidate.size() != element.size() || sorted(e.candidate) != element) continue;
    if (!e.accepted && e.rule != "face_exists" && !(e.step == 1 && e.rule == "emst")) refusal = refusal ? refusal : &e;
    else if (e.accepted) other = other ? other : &e;
  }
  if (refusal) return *refusal;
  if (other) return *other;
  throw std::invalid_argument("--decision " + spec + ": no decision on that element in the trace");
}

void show_decision(const std::vector<TraceEvent>& events, const TraceEvent& e, PictureRequest& request) {
  request.stage = e.step >= 7 ? 7 : std::max(e.step, 1);
  if (e.step == 7) {  // the faces inserted before this pair was taken (and it, when it was inserted)
    std::size_t faces = 0;
    for (const TraceEvent& x : events)
      if (x.step == 7 && x.accepted && x.candidate.size() == 3 && x.line <= e.line) ++faces;
    request.faces = faces;
  }
  const std::vector<std::size_t>& candidate = e.candidate;  // a point, edge, face or a ring/path of Step 3
  if (!candidate.empty()) request.highlights.push_back({candidate, Highlight::Role::kCandidate});
  const std::string verdict = e.accepted ? "accepted" : e.step == 4 ? "deleted" : "refused";
  const char* what = candidate.size() == 2 ? "edge" : candidate.size() == 3 ? (e.step == 7 ? "triangle" : "face")
                                                                            : "candidate";
  request.highlight_label = std::string(what) + " " + verdict;
  if (e.witness_kind == "point" || e.witness_kind == "edge" || e.witness_kind == "face" || e.witness_kind == "objects") {
    if (e.witness_kind == "objects" || e.witness_kind == "point")
      for (std::size_t p : e.witness) request.highlights.push_back({{p}, Highlight::Role::kWitness});
    else
      request.highlights.push_back({e.witness, Highlight::Role::kWitness});
    request.witness_label = "witness " + e.witness_kind;
  } else if (e.witness_kind == "rings") {
    for (auto& ring : split_rings(e))
      if (ring.size() >= 3) request.highlights.push_back({ring, Highlight::Role::kWitness});
    request.witness_label = "witness rings";
  }
  request.story.insert(request.story.begin(), "[trace line " + std::to_string(e.line) + "] " + event_sentence(e));
}

}  // namespace sdg::cli
