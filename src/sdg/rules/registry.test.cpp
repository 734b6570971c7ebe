#include "sdg/rules/registry.hpp"

#include "sdg/core/params.hpp"
#include "sdg/rules/rule_set.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

using namespace sdg;

TEST_CASE("Registry: Rules 1-14 and Definitions 1-5, each with its paper number", "[registry]") {
  const auto& registry = rule_registry();
  REQUIRE(registry.size() == 19);
  for (int k = 1; k <= 14; ++k) {
    const RuleInfo* r = find_rule_info("rule" + std::to_string(k));
    REQUIRE(r != nullptr);
    CHECK(r->paper == "Rule " + std::to_string(k));
    CHECK(find_rule_info(r->name) == r);
    CHECK_FALSE(r->description.empty());
    CHECK_FALSE(r->steps.empty());
  }
  for (int k = 1; k <= 5; ++k) {
    const RuleInfo* d = find_rule_info("def" + std::to_string(k));
    REQUIRE(d != nullptr);
    CHECK(d->paper == "Definition " + std::to_string(k));
  }
  CHECK(find_rule_info("rule15") == nullptr);
  CHECK(find_rule_info("degenerate") == nullptr);
}

TEST_CASE("Registry: every entry is in the evaluation order of each step that applies it, and only there",
          "[registry]") {
  for (const RuleInfo& r : rule_registry())
    for (int step = 1; step <= 7; ++step) {
      const auto& order = rules_of_step(step);
      const bool listed = std::find(order.begin(), order.end(), r.name) != order.end();
      const bool applies = std::find(r.steps.begin(), r.steps.end(), step) != r.steps.end();
      CHECK(listed == applies);
    }
  for (int step = 1; step <= 7; ++step)
    for (const std::string& name : rules_of_step(step)) CHECK((find_rule_info(name) || name == "degenerate"));
}

TEST_CASE("Registry: an entry's forms fit the candidates of the steps that apply it", "[registry]") {
  // The entries a step decides within its own search have no form.
  const std::set<std::string> searched = {"rule05", "rule07", "def1", "def2", "def3", "def4", "def5"};
  for (const RuleInfo& r : rule_registry()) {
    INFO(r.name);
    CHECK((r.edge_form == nullptr && r.triangle_form == nullptr) == (searched.count(r.name) == 1));
    if (r.triangle_form && !r.edge_form) CHECK(r.steps == std::vector<int>{7});  // only Step 7's triangle
    if (r.triangle_form) CHECK(std::count(r.steps.begin(), r.steps.end(), 7) == 1);
    if (r.edge_form)
      for (int step : r.steps) CHECK(std::set<int>{2, 4, 5, 6, 7}.count(step) == 1);  // edges; Step 7's closing edge
  }
}

TEST_CASE("Registry: the parameters an entry reads are those that name it in the parameter table", "[registry]") {
  std::set<std::string> names;
  for (const ParamDescriptor& d : param_descriptors()) names.insert(d.name);
  for (const RuleInfo& r : rule_registry())
    for (const std::string& p : r.params) CHECK(names.count(p) == 1);
  for (const ParamDescriptor& d : param_descriptors()) {
    const std::string used_by = d.used_by;
    if (used_by.rfind("Step", 0) == 0) continue;  // Step 2's own parameters, no rule's
    bool found = false;
    for (const RuleInfo& r : rule_registry())
      if (r.paper == used_by) found = std::find(r.params.begin(), r.params.end(), d.name) != r.params.end();
    CHECK(found);
  }
}

TEST_CASE("RuleSet: disable and enable by name, and what a step needs cannot be disabled", "[registry]") {
  RuleSet rules;
  CHECK(rules.is_default());
  CHECK(rules.summary() == "all 14 rules and 5 definitions of the paper");
  rules.disable("rule13");
  rules.disable("rule1");
  CHECK_FALSE(rules.enabled("rule13"));
  CHECK_FALSE(rules.enabled("rule01"));
  CHECK(rules.disabled() == std::vector<std::string>{"rule01", "rule13"});
  CHECK(rules.summary() == "without rule01, rule13");
  rules.check();
  rules.enable("rule01");
  CHECK(rules.enabled("rule1"));
  CHECK_THROWS_AS(rules.disable("rule99"), std::invalid_argument);
  CHECK_THROWS_AS(rules.disable("def4"), std::invalid_argument);    // Step 6 searches almost parallel edges
  CHECK_THROWS_AS(rules.disable("rule05"), std::invalid_argument);  // Step 5 joins what Rule 5 admits
  CHECK_THROWS_AS(rules.disable("degenerate"), std::invalid_argument);
}

TEST_CASE("RuleSet: an enabled rule that needs a disabled one is refused", "[registry]") {
  RuleSet def5_only;
  def5_only.disable("def5");
  CHECK_THROWS_AS(def5_only.check(), std::invalid_argument);  // Rule 14 is defined by Definition 5
  def5_only.disable("rule14");
  def5_only.check();
  RuleSet rule9;
  rule9.disable("rule09");  // Definition 5's triangulations have at most two triangles at an edge
  CHECK_THROWS_AS(rule9.check(), std::invalid_argument);
  RuleSet def3;
  def3.disable("def3");
  CHECK_THROWS_AS(def3.check(), std::invalid_argument);
  RuleSet all;
  all.disable("all");
  all.check();
  CHECK(all.disabled().size() == 17);  // every entry but Rule 5 and Definition 4
  all.enable("rule14");
  CHECK_THROWS_AS(all.check(), std::invalid_argument);
  all.enable("all");
  CHECK(all.is_default());
}

TEST_CASE("RuleSet: user-defined rules need a name of their own and a step they can apply to", "[registry]") {
  RuleSet rules;
  const EdgeRule accept_all = [](const RuleContext&, const EdgeCandidate&) { return Verdict::accept(); };
  rules.add_edge_rule({"max_edge_length", "edges up to a length", {2, 5, 6, 7}, accept_all});
  CHECK(rules.user_rules() == std::vector<std::string>{"max_edge_length"});
  CHECK(rules.summary() == "with max_edge_length");
  CHECK_THROWS_AS(rules.add_edge_rule({"max_edge_length", "again", {2}, accept_all}), std::invalid_argument);
  CHECK_THROWS_AS(rules.add_edge_rule({"rule01", "a built-in name", {2}, accept_all}), std::invalid_argument);
  CHECK_THROWS_AS(rules.add_edge_rule({"other", "no such step", {3}, accept_all}), std::invalid_argument);
  const TriangleRule accept_triangles = [](const RuleContext&, const TriangleCandidate&) { return Verdict::accept(); };
  CHECK_THROWS_AS(rules.add_triangle_rule({"t", "not Step 6", {6}, accept_triangles}), std::invalid_argument);
  rules.add_triangle_rule({"t", "Step 7", {7}, accept_triangles});
  rules.disable("max_edge_length");
  CHECK(rules.user_rules() == std::vector<std::string>{"t"});
  CHECK(rules.summary() == "without max_edge_length; with t");
}
