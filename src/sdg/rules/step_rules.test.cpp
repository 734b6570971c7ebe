#include "sdg/rules/step_rules.hpp"

#include "sdg/core/params.hpp"
#include "sdg/core/point_set.hpp"
#include "sdg/core/readings.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/new_edge_rules.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

using namespace sdg;

namespace {

template <class Candidate>
std::vector<std::string> names(const StepRules<Candidate>& rules) {
  std::vector<std::string> out;
  for (const auto& r : rules) out.push_back(r.name);
  return out;
}

PointSet four_points() {
  PointSet set;
  set.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  return set;
}

// Four points and the indices Steps 2-7 offer their rules.
struct Scene {
  PointSet points = four_points();
  Params params;
  RuleContext context{points, params};
  ReadingSet readings;
  Sdg graph{4};
  Features features;
  FeatureIndex feature_index{features, 4};
  std::vector<std::pair<std::size_t, std::size_t>> separated;
  Rule01Index overlay{context, graph};
  TriangleIntersection intersection{points.points};

  StepInputs inputs(int step, const RuleSet& rules) const {
    StepInputs in{step, context, rules, readings, graph};
    in.rule01_index = &overlay;
    in.features = &feature_index;
    in.separated_rings = &separated;
    in.intersection = &intersection;
    return in;
  }
};

// Rule 14 is never asked in these tests.
struct NoFans final : FansAroundPoints {
  TriangulationAroundPoint& around(std::size_t) override { throw std::logic_error("no fans"); }
  TriangulationAroundPoint& around_with(std::size_t, std::size_t) override { throw std::logic_error("no fans"); }
  const std::function<bool(std::size_t, std::size_t, std::size_t)>& admits() const override { return none_; }
  std::function<bool(std::size_t, std::size_t, std::size_t)> none_;
};

const auto refuse = [](const RuleContext&, const EdgeCandidate&) { return Verdict::reject(); };

}  // namespace

TEST_CASE("edge_rules_of_step: the registry's forms in rules_of_step's order under their trace names, then user rules",
          "[registry]") {
  const Scene s;
  RuleSet all;
  all.add_edge_rule({"no_new_edges", "refuses every new edge", {2, 6}, refuse});
  const StepRules<EdgeCandidate> step6 = edge_rules_of_step(s.inputs(6, all));
  CHECK(names(step6) == std::vector<std::string>{"rule08_object", "rule06_quadrilateral", "rule01_overlaying_edges",
                                                 "rule02_thin_triangle", "no_new_edges"});
  CHECK(step6.front().entry == find_rule_info("rule08"));
  CHECK(step6.back().entry == nullptr);  // a user rule is no registry entry
  CHECK(names(edge_rules_of_step(s.inputs(2, all))) ==
        std::vector<std::string>{"rule01_overlaying_edges", "rule02_thin_triangle", "no_new_edges"});
  CHECK(names(edge_rules_of_step(s.inputs(4, all))) ==
        std::vector<std::string>{"rule03_graph_clustering", "rule04_ring_clustering"});
  RuleSet without01 = all;
  without01.disable("rule01");
  CHECK(names(edge_rules_of_step(s.inputs(6, without01))) ==
        std::vector<std::string>{"rule08_object", "rule06_quadrilateral", "rule02_thin_triangle", "no_new_edges"});

  // The forms decide: Rule 8 refuses to join two points of different objects
  // (each point of the empty graph is one); in Step 2 Rules 1 and 2 hold for
  // the edge 0-1 and the user rule refuses it.
  const EdgeCandidate c6{6, s.graph, edge_key(0, 1), std::nullopt};
  const auto [failed6, verdict6] = first_failure(step6, c6);
  REQUIRE(failed6);
  CHECK(failed6->name == "rule08_object");
  CHECK(verdict6.witness_kind == WitnessKind::kObjects);
  const StepRules<EdgeCandidate> step2 = edge_rules_of_step(s.inputs(2, all));
  const auto [failed2, verdict2] = first_failure(step2, EdgeCandidate{2, s.graph, edge_key(0, 1), std::nullopt});
  REQUIRE(failed2);
  CHECK(failed2->name == "no_new_edges");
  CHECK_FALSE(verdict2.accepted);
}

TEST_CASE("triangle_rules_of_step: Step 7's order, its own refusal, the edge forms on the closing edge",
          "[registry]") {
  const Scene s;
  NoFans fans;
  const RuleSet all;
  StepInputs in = s.inputs(7, all);
  in.fans = &fans;
  const std::vector<StepRule<TriangleCandidate>> own = {
      {"degenerate", [](const TriangleCandidate&) { return Verdict::accept(); }, nullptr}};
  const StepRules<TriangleCandidate> rules = triangle_rules_of_step(in, own);
  // Step 7 records the registry names; its own refusal "degenerate" keeps its name.
  CHECK(names(rules) == std::vector<std::string>{"rule13", "degenerate", "rule09", "rule12", "rule01", "rule02",
                                                 "rule11", "rule10", "rule14"});
  RuleSet without = all;
  without.disable("rule13");
  without.disable("rule02");
  StepInputs in_without = s.inputs(7, without);
  in_without.fans = &fans;
  CHECK(names(triangle_rules_of_step(in_without, own)) ==
        std::vector<std::string>{"degenerate", "rule09", "rule12", "rule01", "rule11", "rule10", "rule14"});
  // An own refusal must be the step's, and no registry entry.
  CHECK_THROWS_AS(triangle_rules_of_step(in, {{"rule09", own[0].test, nullptr}}), std::logic_error);
  CHECK_THROWS_AS(triangle_rules_of_step(in, {{"flat", own[0].test, nullptr}}), std::logic_error);
}

TEST_CASE("The Rules a note names: in force, in the paper's numbering, in words", "[registry]") {
  CHECK(paper_rules_by_number({"rule08", "rule06", "def4", "rule01", "rule02", "user"}) ==
        std::vector<std::string>{"rule01", "rule02", "rule06", "rule08"});
  CHECK(paper_names({"rule01", "rule02"}) == std::vector<std::string>{"Rule 1", "Rule 2"});
  CHECK(rules_in_words({"rule05", "rule01", "rule02"}) == "Rules 5, 1 and 2");
  CHECK(rules_in_words({"rule05", "rule01"}) == "Rules 5 and 1");
  CHECK(rules_in_words({"rule05"}) == "Rule 5");
  CHECK(rules_in_words({}).empty());
  CHECK(and_list({"length", "Rule 1", "Rule 2"}) == "length, Rule 1 and Rule 2");
  CHECK(and_list({"length"}) == "length");

  const Scene s;
  RuleSet without02;
  without02.disable("rule02");
  CHECK(paper_rules_in(edge_rules_of_step(s.inputs(6, RuleSet()))) ==
        std::vector<std::string>{"rule01", "rule02", "rule06", "rule08"});
  CHECK(paper_rules_in(edge_rules_of_step(s.inputs(6, without02))) ==
        std::vector<std::string>{"rule01", "rule06", "rule08"});
}

TEST_CASE("Registry: trace names per step, and the count of rules and definitions", "[registry]") {
  CHECK(trace_name("rule01", 2) == "rule01_overlaying_edges");
  CHECK(trace_name("rule01", 7) == "rule01");
  CHECK(trace_name("def1", 3) == "def1_ring");
  CHECK(trace_name("def4", 6) == "def4");
  CHECK(trace_name("rule07", 6) == "rule07_search_space");
  CHECK(trace_name("degenerate", 7) == "degenerate");
  CHECK(all_rules_text() == "all 14 rules and 5 definitions of the paper");
}

TEST_CASE("ClosingEdge: Step 7 applies an edge rule to the closing edge ab only while ab is not in G", "[registry]") {
  PointSet points;
  const Params params;
  const RuleContext context{points, params};
  Sdg graph(3);
  graph.add_edge(0, 1, 1);
  graph.add_edge(0, 2, 1);
  const FaceSet faces(3);
  const TriangleCandidate t{graph, faces, 0, 1, 2, {0, 1, 2}};
  std::vector<EdgeKey> seen;
  const StepRules<TriangleCandidate> rules = {{"rule01",
                                               lifted<TriangleCandidate>(
                                                   [&seen](const EdgeCandidate& c) {
                                                     seen.push_back(c.edge);
                                                     CHECK(c.step == 7);
                                                     CHECK_FALSE(c.partner);
                                                     return Verdict::rejected_by_point(0);
                                                   },
                                                   ClosingEdge{}),
                                               nullptr}};
  CHECK_FALSE(first_failure(rules, t).second.accepted);
  CHECK(seen == std::vector<EdgeKey>{edge_key(1, 2)});
  graph.add_edge(1, 2, 7);
  CHECK(first_failure(rules, t).second.accepted);  // ab is in G: the rule has nothing to judge
  CHECK(seen.size() == 1);

  // User-defined edge rules of Step 7 take the same lift.
  RuleSet set;
  set.disable("all");
  set.add_edge_rule({"no_new_edges", "refuses every new edge", {7},
                     [](const RuleContext&, const EdgeCandidate&) { return Verdict::reject(); }});
  const ReadingSet readings;
  StepInputs in{7, context, set, readings, graph};
  const StepRules<TriangleCandidate> user = triangle_rules_of_step(in, {});
  REQUIRE(names(user) == std::vector<std::string>{"no_new_edges"});
  CHECK(first_failure(user, t).second.accepted);
  graph.remove_edge(1, 2);
  CHECK(first_failure(user, t).first == &user[0]);
}
