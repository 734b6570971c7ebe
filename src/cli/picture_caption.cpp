#include "cli/picture_caption.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/rules/registry.hpp"

#include <algorithm>
#include <sstream>

namespace sdg::cli {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// "Rules 1, 2, 9–12, 14" for the numbers 1 2 9 10 11 12 14.
std::string numbers_text(const char* one, const char* many, std::vector<int> n) {
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  std::string out;
  for (std::size_t i = 0; i < n.size();) {
    std::size_t j = i;
    while (j + 1 < n.size() && n[j + 1] == n[j] + 1) ++j;
    out += (out.empty() ? "" : ", ") + std::to_string(n[i]);
    if (j >= i + 2) out += "–" + std::to_string(n[j]);
    else if (j == i + 1) out += ", " + std::to_string(n[j]);
    i = j + 1;
  }
  return (n.size() == 1 ? one : many) + std::string(" ") + out;
}

// Rules and definitions of a registry name list, as "Rules 3, 4; Definition 3".
std::string entries_text(const std::vector<std::string>& names) {
  std::vector<int> rules, defs;
  for (const std::string& name : names) {
    const RuleInfo* info = find_rule_info(name);
    if (!info) continue;
    if (name.rfind("rule", 0) == 0) rules.push_back(std::stoi(name.substr(4)));
    else defs.push_back(std::stoi(name.substr(3)));
  }
  std::string out;
  if (!rules.empty()) out = numbers_text("Rule", "Rules", rules);
  if (!defs.empty()) out += (out.empty() ? "" : "; ") + numbers_text("Definition", "Definitions", defs);
  return out;
}

// The rules of a step in the registry's order, as "Rules 13, 9, 12 and 14".
std::string rules_in_order_text(int step) {
  std::vector<std::string> numbers;
  for (const std::string& name : rules_of_step(step))
    if (name.rfind("rule", 0) == 0 && find_rule_info(name)) numbers.push_back(std::to_string(std::stoi(name.substr(4))));
  std::string out = numbers.size() == 1 ? "Rule " : "Rules ";
  for (std::size_t k = 0; k < numbers.size(); ++k)
    out += (k == 0 ? "" : k + 1 == numbers.size() ? " and " : ", ") + numbers[k];
  return out;
}

}  // namespace

std::string stage_title(int stage) {
  if (stage == 0) return "point set P";
  if (stage == 7) return "reconstruction";
  return "SDG(" + std::to_string(stage) + ")";
}

std::string stage_caption(int stage, const std::vector<std::string>& disabled) {
  static const char* what[] = {"the input points",
                               "Step 1: Euclidean minimum spanning tree",
                               "Step 2: leaves extended",
                               "Step 3: rings and paths",
                               "Step 4: clustering",
                               "Step 5: path ends connected",
                               "Step 6: associated edges",
                               "Step 7: triangle filling"};
  const int s = std::clamp(stage, 0, 7);
  std::string caption = what[s];
  if (s < 2) return caption;
  std::vector<std::string> on, off;
  for (const std::string& name : rules_of_step(s))
    (contains(disabled, name) ? off : on).push_back(name);
  std::string rules = entries_text(on);
  const std::string without = entries_text(off);
  if (!without.empty()) rules += (rules.empty() ? "" : "; ") + without + " off";
  return caption + (rules.empty() ? "" : " (" + rules + ")");
}

std::vector<std::string> stage_story(int stage) {
  switch (std::clamp(stage, 0, 7)) {
    case 0: return {"Unorganized points, nothing else: no normals, no neighbourhoods."};
    case 1:
      return {"SDG(1) is the Euclidean minimum spanning tree (Assumption 1): its edges lie on the surface,",
              "and separate objects are joined by single, conspicuously long edges."};
    case 2:
      return {"Every leaf looks into a search cone opposite its edge and is joined to the closest point there,",
              "unless the new edge overlays an edge (Rule 1) or makes a thin triangle (Rule 2)."};
    case 3:
      return {"No edge is added: cycles with large angles are rings (Definition 1),",
              "almost straight chains are paths (Definition 2)."};
    case 4:
      return {"Edges much longer than the edges near them are deleted (Rule 3), and edges between rings",
              "whose centroid connection is almost perpendicular to both normals (Rule 4): the objects fall apart."};
    case 5:
      return {"Path ends that continue each other are joined (Rule 5), if Rules 1 and 2 allow the edge."};
    case 6:
      return {"Every edge e looks for an almost parallel edge e1 beside it (Definition 4, Rule 7); the two sides",
              "of the quadrilateral are added when Rules 6, 8, 1 and 2 hold: the wire frame closes."};
    default:
      return {"Edge pairs are taken smallest angle first; each induces a triangle unless a rule refuses it:",
              rules_in_order_text(7) + " (the optimal triangulation around a point, Definition 5)."};
  }
}

std::vector<std::string> disabled_in_rule_set_note(const std::string& note) {
  std::vector<std::string> out;
  if (note.rfind("without ", 0) != 0) return out;
  std::string list = note.substr(8);
  const auto with = list.find("; with ");
  if (with != std::string::npos) list.resize(with);
  const auto with2 = list.find(" with ");
  if (with2 != std::string::npos) list.resize(with2);
  std::istringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    name.erase(0, name.find_first_not_of(' '));
    name.erase(name.find_last_not_of(' ') + 1);
    if (!name.empty()) out.push_back(name);
  }
  return out;
}

std::vector<std::string> changed_params(const Params& params) {
  const Params defaults;
  std::vector<std::string> out;
  for (const ParamDescriptor& d : param_descriptors())
    if (params.*d.member != defaults.*d.member)
      out.push_back(std::string(d.name) + " = " + to_decimal(params.*d.member) + " (default " +
                    to_decimal(defaults.*d.member) + ")");
  return out;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '\'': out += "&apos;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<std::string> wrap_words(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string word, line;
  auto length = [](const std::string& s) {  // characters, not bytes (°, ×, –)
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xc0) != 0x80;
    return n;
  };
  while (in >> word) {
    if (!line.empty() && length(line) + 1 + length(word) > width) lines.push_back(line), line.clear();
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace sdg::cli
