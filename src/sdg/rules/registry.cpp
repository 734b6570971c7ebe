#include "sdg/rules/registry.hpp"

#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"
#include "sdg/rules/rule04_ring_clustering.hpp"
#include "sdg/rules/rule06_quadrilateral.hpp"
#include "sdg/rules/rule08_object.hpp"
#include "sdg/rules/rule09_triangle_incidence.hpp"
#include "sdg/rules/rule10_triangle_intersection.hpp"
#include "sdg/rules/rule11_overlaying_faces.hpp"
#include "sdg/rules/rule12_face_pair_angle.hpp"
#include "sdg/rules/rule13_edge_pair_angle.hpp"
#include "sdg/rules/rule14_smoothness.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sdg {

const std::vector<RuleInfo>& rule_registry() {
  static const std::vector<RuleInfo> table = {
      {"rule01", "rule01_overlaying_edges", "Rule 1", "Overlaying Edges Rule",
       "a new edge must not overlay an edge of the graph (tetrahedron nearly flat at either edge)", {2, 5, 6, 7},
       {"edge_overlay_anglemin"}, {}, 0, "", rule01_edge_form, nullptr},
      {"rule02", "rule02_thin_triangle", "Rule 2", "Thin Triangle Rule",
       "a new edge ab is refused when a point beside it sees ab under an angle below the minimum at a or b",
       {2, 5, 6, 7}, {"thin_triangle_anglemin"}, {}, 0, "", rule02_edge_form, rule02_triangle_form},
      {"rule03", "rule03_graph_clustering", "Rule 3", "Graph Clustering Rule",
       "an edge much longer than the edges near one of its end points is deleted, unless it connects rings or a "
       "ring and a path",
       {4}, {"clustering_factormax"}, {}, 0, "", rule03_edge_form, nullptr},
      {"rule04", "rule04_ring_clustering", "Rule 4", "Ring Clustering Rule",
       "an edge between two rings whose centroid connection is almost perpendicular to both normals is deleted",
       {4}, {}, {"def3"}, 0, "", rule04_edge_form, nullptr},
      {"rule05", "rule05_path_connection", "Rule 5", "Path Connection Rule",
       "two path ends are joined when the path definition holds across the joint and the edge is not too long",
       {5}, {"path_conn_factormax", "path_classifier_anglemin"}, {}, 5,
       "Step 5 joins exactly the path ends that Rule 5 admits"},
      {"rule06", "rule06_quadrilateral", "Rule 6", "Quadrilateral Rule",
       "a new side of a Step 6 quadrilateral must not enclose a small angle with an edge at its end points", {6},
       {"quadri_edge_anglemin"}, {}, 0, "", rule06_edge_form, nullptr},
      {"rule07", "rule07_search_space", "Rule 7", "Search Space Rule",
       "the partner edge of Step 6 lies beside e: its midpoint direction is at least the minimum off e's line",
       {6}, {"search_space_anglemin"}, {}, 0, ""},
      {"rule08", "rule08_object", "Rule 8", "Object Rule",
       "a new side of a Step 6 quadrilateral must not join two objects or two rings that Step 4 separated", {6}, {},
       {}, 0, "", rule08_edge_form, nullptr},
      {"rule09", "rule09", "Rule 9", "Triangle Incidence Rule", "at most two triangles at an edge", {7}, {}, {}, 0, "", nullptr, rule09_triangle_form},
      {"rule10", "rule10", "Rule 10", "Triangle Intersection Rule", "triangles do not intersect each other", {7}, {}, {}, 0,
       "", nullptr, rule10_triangle_form},
      {"rule11", "rule11", "Rule 11", "Overlaying Faces Rule",
       "no point close above the new triangle (the faces it spans with an edge must not fold onto it)", {7},
       {"overlay_anglemin"}, {}, 0, "", nullptr, rule11_triangle_form},
      {"rule12", "rule12", "Rule 12", "Face Pair/Angle Rule",
       "the new triangle and a triangle at a common edge enclose at least the minimum dihedral angle (no foldover)",
       {7}, {"facepair_anglemin"}, {}, 0, "", nullptr, rule12_triangle_form},
      {"rule13", "rule13", "Rule 13", "Edge Pair/Angle Rule",
       "the edge pair inducing a triangle encloses at most the maximum angle (border and hole detection)", {7},
       {"edgepair_anglemax"}, {}, 0, "", nullptr, rule13_triangle_form},
      {"rule14", "rule14", "Rule 14", "Smoothness Rule",
       "the triangle lies in an optimal triangulation around its edge pair's point (Definition 5)", {7}, {},
       {"def5", "rule09"}, 0, "", nullptr, rule14_triangle_form},
      {"def1", "def1_ring", "Definition 1", "Ring",
       "a cycle turning consistently by small angles around a plane: Step 3 classifies its edges as a ring", {3},
       {"ring_classifier_anglemin", "ring_classifier_percentagemax"}, {}, 0, ""},
      {"def2", "def2_path", "Definition 2", "Path",
       "a chain of edges continuing almost straight: Step 3 classifies its edges as a path", {3, 5},
       {"path_classifier_anglemin"}, {}, 0, ""},
      {"def3", "def3", "Definition 3", "Almost Perpendicular",
       "two vectors enclose at least the minimum angle on both sides (Rule 4's condition 1)", {4},
       {"almost_perpendicular_classifier_anglemin"}, {}, 0, ""},
      {"def4", "def4", "Definition 4", "Almost Parallel",
       "two edges enclose at most the maximum angle: the partners Step 6 joins into a quadrilateral", {6},
       {"almost_parallel_classifier_anglemax"}, {}, 6, "Step 6 searches the nearest almost parallel edge"},
      {"def5", "def5", "Definition 5", "Optimal Triangulation Around a Point",
       "the triangulations around a point that maximise the sum of the dihedral angles at its edges (Rule 14)", {7},
       {}, {}, 0, ""},
  };
  return table;
}

const RuleInfo* find_rule_info(const std::string& name) {
  std::string key = name;
  if (key.size() == 5 && key.compare(0, 4, "rule") == 0) key.insert(4, "0");  // rule1 -> rule01
  for (const RuleInfo& r : rule_registry())
    if (r.name == key) return &r;
  return nullptr;
}

const std::vector<std::string>& rules_of_step(int step) {
  static const std::vector<std::vector<std::string>> order = {
      {},                                                                            // Step 1: the EMST
      {"rule01", "rule02"},                                                          // Step 2
      {"def1", "def2"},                                                              // Step 3
      {"rule03", "rule04", "def3"},                                                  // Step 4
      {"rule05", "def2", "rule01", "rule02"},                                        // Step 5
      {"def4", "rule07", "rule08", "rule06", "rule01", "rule02"},                    // Step 6
      {"rule13", "degenerate", "rule09", "rule12", "rule01", "rule02", "rule11", "rule10", "rule14", "def5"},  // 7
  };
  if (step < 1 || step > int(order.size())) throw std::invalid_argument("no step " + std::to_string(step));
  return order[std::size_t(step - 1)];
}

std::string trace_name(const std::string& name, int step) {
  if (step == 7) return name;
  const RuleInfo* r = find_rule_info(name);
  return r ? r->trace_name : name;
}

std::vector<std::string> paper_rules_by_number(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const RuleInfo& r : rule_registry())  // Rules 1-14 in order, then the Definitions
    if (r.paper.rfind("Rule ", 0) == 0 && std::find(names.begin(), names.end(), r.name) != names.end())
      out.push_back(r.name);
  return out;
}

std::vector<std::string> paper_names(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    const RuleInfo* r = find_rule_info(n);
    out.push_back(r ? r->paper : n);
  }
  return out;
}

std::string and_list(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t k = 0; k < items.size(); ++k)
    out += (k == 0 ? "" : k + 1 == items.size() ? " and " : ", ") + items[k];
  return out;
}

std::string rules_in_words(const std::vector<std::string>& names) {
  std::vector<std::string> numbers;
  for (const std::string& paper : paper_names(names))
    numbers.push_back(paper.rfind("Rule ", 0) == 0 ? paper.substr(5) : paper);
  if (numbers.empty()) return "";
  return (numbers.size() == 1 ? "Rule " : "Rules ") + and_list(numbers);
}

std::string all_rules_text() {
  std::size_t rules = 0, definitions = 0;
  for (const RuleInfo& r : rule_registry()) (r.paper.rfind("Rule ", 0) == 0 ? rules : definitions) += 1;
  return "all " + std::to_string(rules) + " rules and " + std::to_string(definitions) + " definitions of the paper";
}

std::string rules_table() {
  std::ostringstream out;
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s.empty() ? std::string("-") : s;
  };
  for (const RuleInfo& r : rule_registry()) {
    std::string steps;
    for (int s : r.steps) steps += (steps.empty() ? "" : ", ") + std::to_string(s);
    out << r.name << "  " << r.paper << " (" << r.title << ")\n"
        << "    " << r.description << "\n"
        << "    steps: " << steps << "; reads: " << list(r.params);
    if (!r.needs.empty()) out << "; needs: " << list(r.needs);
    if (r.required_by_step != 0) out << "; required by Step " << r.required_by_step << " (" << r.required_because << ")";
    out << '\n';
  }
  out << "\nOrder of evaluation per step (the first rule that fails is recorded; Step 7's `degenerate`\n"
         "is the step's own refusal of collinear triangles, Definition 5's remark, and cannot be disabled):\n";
  for (int step = 1; step <= 7; ++step) out << "  Step " << step << ": " << list(rules_of_step(step)) << '\n';
  out << "\nUser-defined rules (library API, rules/rule_set.hpp) follow the built-in ones of their step.\n";
  return out.str();
}

}  // namespace sdg
