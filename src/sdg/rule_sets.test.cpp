// Rule sets end to end: ablations, user-defined edge and triangle rules.
#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <map>

using namespace sdg;

namespace {

PipelineResult run(const PointSet& set, const RuleSet& rules, bool brute, Trace& trace) {
  const Params params;
  return run_pipeline({set, params, brute, rules}, kFinalStage, trace);
}

// New edges per step (1..7) of a run.
std::map<int, std::size_t> edges_added(const PipelineResult& r) {
  std::map<int, std::size_t> out;
  const Sdg& last = r.stages.back();
  for (const auto& [a, b] : last.edges()) ++out[last.info(a, b).step];
  return out;
}

}  // namespace

TEST_CASE("Rule sets: each single ablation gives the same stages and mesh in the brute and the indexed form",
          "[registry]") {
  testing::RandomPoints random(11);
  const PointSet set = make_point_set(random.sphere(60), "sphere");
  for (const std::vector<std::string>& off :
       std::vector<std::vector<std::string>>{{"rule01"}, {"rule02"}, {"rule03"}, {"rule04"}, {"rule06"}, {"rule07"},
                                             {"rule08"}, {"rule09", "rule14"}, {"rule10"}, {"rule11"}, {"rule12"},
                                             {"rule13"}, {"rule14"}, {"def1"}, {"def2"}}) {
    RuleSet rules;
    for (const auto& name : off) rules.disable(name);
    Trace a, b;
    const PipelineResult indexed = run(set, rules, false, a), brute = run(set, rules, true, b);
    INFO("without " << off.front());
    CHECK(indexed.faces == brute.faces);
    for (std::size_t k = 0; k < indexed.stages.size(); ++k) CHECK(indexed.stages[k].edges() == brute.stages[k].edges());
  }
}

TEST_CASE("Rule sets: a user-defined edge rule judges every new edge of Steps 2, 5, 6, 7 and is traced by name",
          "[registry]") {
  testing::RandomPoints random(3);
  const PointSet set = make_point_set(random.sphere(300), "sphere");
  Trace default_trace;
  const PipelineResult plain = run(set, RuleSet(), false, default_trace);
  const std::map<int, std::size_t> added = edges_added(plain);
  REQUIRE(added.count(2));
  REQUIRE(added.count(7));
  RuleSet rules;
  std::map<int, std::size_t> asked;
  rules.add_edge_rule({"no_new_edges", "refuses every new edge", {2, 5, 6, 7},
                       [&asked](const RuleContext&, const EdgeCandidate& c) {
                         ++asked[c.step];
                         return Verdict::rejected_by_edge(c.edge.first, c.edge.second);
                       }});
  Trace trace(true);
  const PipelineResult none = run(set, rules, false, trace);
  const std::map<int, std::size_t> kept = edges_added(none);
  for (int step : {2, 5, 6, 7}) CHECK(kept.count(step) == 0);
  CHECK(kept.at(1) == set.size() - 1);  // the EMST has no rules
  for (int step : {2, 7}) CHECK(asked[step] > 0);
  std::size_t traced = 0;
  for (const Decision& d : trace.decisions()) traced += d.rule == "no_new_edges" && !d.accepted ? 1 : 0;
  CHECK(traced > 0);
  CHECK(trace.decisions().front().note == "with no_new_edges");
  // SDG(6) is then the EMST (less Step 4's deletions): a forest, which has no triangle.
  CHECK(none.faces.empty());
}

TEST_CASE("Rule sets: a user-defined triangle rule and a Step 4 edge rule", "[registry]") {
  testing::RandomPoints random(4);
  const PointSet set = make_point_set(random.sphere(200), "sphere");
  RuleSet no_faces;
  no_faces.add_triangle_rule({"no_faces", "refuses every triangle", {7},
                              [](const RuleContext&, const TriangleCandidate& t) {
                                return Verdict::rejected_by_face(t.face);
                              }});
  Trace trace;
  const PipelineResult r = run(set, no_faces, false, trace);
  CHECK(r.faces.empty());
  CHECK(r.step7_verdicts.at("no_faces") > 0);
  no_faces.disable("no_faces");
  CHECK_FALSE(run(set, no_faces, false, trace).faces.empty());

  RuleSet delete_all;
  delete_all.add_edge_rule({"delete_all", "Step 4 deletes every edge", {4},
                            [](const RuleContext&, const EdgeCandidate&) { return Verdict::reject(); }});
  const PipelineResult deleted = run(set, delete_all, false, trace);
  CHECK(deleted.stages[3].edge_count() == 0);
  CHECK(deleted.clustering.objects.isolated_points == set.size());
}
