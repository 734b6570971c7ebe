#include "sdg/rules/step_rules.hpp"

#include "sdg/core/params.hpp"
#include "sdg/rules/new_edge_rules.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>
#include <vector>

using namespace sdg;

namespace {

std::vector<std::string> names(const StepRules<EdgeCandidate>& rules) {
  std::vector<std::string> out;
  for (const auto& r : rules) out.push_back(r.name);
  return out;
}

const auto refuse = [](const EdgeCandidate&) { return Verdict::reject(); };

}  // namespace

TEST_CASE("bind_step_rules: the registry's order and trace names, whatever order the step lists its rules in",
          "[registry]") {
  const RuleSet all;
  const std::vector<BuiltinRule<EdgeCandidate>> step6 = {
      {"rule02", refuse}, {"rule01", refuse}, {"rule06", refuse}, {"rule08", refuse}};
  CHECK(names(bind_step_rules(all, 6, step6)) ==
        std::vector<std::string>{"rule08_object", "rule06_quadrilateral", "rule01_overlaying_edges",
                                 "rule02_thin_triangle"});
  // Step 7 records the registry names; its own refusal "degenerate" keeps its name.
  const std::vector<BuiltinRule<EdgeCandidate>> step7 = {{"rule01", refuse}, {"degenerate", refuse}, {"rule13", refuse}};
  CHECK(names(bind_step_rules(all, 7, step7)) == std::vector<std::string>{"rule13", "degenerate", "rule01"});
  RuleSet without01;
  without01.disable("rule01");
  CHECK(names(bind_step_rules(without01, 6, step6)) ==
        std::vector<std::string>{"rule08_object", "rule06_quadrilateral", "rule02_thin_triangle"});
  CHECK_THROWS_AS(bind_step_rules(all, 2, step6), std::logic_error);  // Rule 6 is no rule of Step 2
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
  const BuiltinRule<EdgeCandidate> edge_rule{"rule01", [&seen](const EdgeCandidate& c) {
                                               seen.push_back(c.edge);
                                               CHECK(c.step == 7);
                                               CHECK_FALSE(c.partner);
                                               return Verdict::rejected_by_point(0);
                                             }};
  const StepRules<TriangleCandidate> rules =
      bind_step_rules(RuleSet(), 7, lifted<TriangleCandidate>(std::vector{edge_rule}, ClosingEdge{}));
  REQUIRE(rules.size() == 1);
  CHECK_FALSE(first_failure(rules, t).second.accepted);
  CHECK(seen == std::vector<EdgeKey>{edge_key(1, 2)});
  graph.add_edge(1, 2, 7);
  CHECK(first_failure(rules, t).second.accepted);  // ab is in G: the rule has nothing to judge
  CHECK(seen.size() == 1);

  // User-defined edge rules of Step 7 take the same lift.
  RuleSet set;
  set.add_edge_rule({"no_new_edges", "refuses every new edge", {7},
                     [](const RuleContext&, const EdgeCandidate&) { return Verdict::reject(); }});
  StepRules<TriangleCandidate> user;
  append_user_rules(set, context, 7, set.edge_rules(), user, ClosingEdge{});
  REQUIRE(user.size() == 1);
  CHECK(first_failure(user, t).second.accepted);
  graph.remove_edge(1, 2);
  CHECK(first_failure(user, t).first == &user[0]);
}
