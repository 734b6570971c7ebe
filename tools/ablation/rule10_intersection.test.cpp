// Rule ablation, Rule 10 (docs/spec/rules.md): two triangles of SDG(6) that
// pass through each other like chain links, far enough from each other's
// vertices that no other rule objects. The default inserts the first (the
// smaller angle) and refuses the second by the Triangle Intersection Rule,
// with the first as witness (and nothing else refuses anything); with Rule 10 disabled both are inserted and the
// independent checker (`sdg verify`'s certify) reports their intersection —
// the checker and the rule agree. On the pipeline's own graphs Rules 11 and 14
// refuse such triangles first (the ablation table), hence a hand-made SDG(6).
#include "sdg/core/face_set.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/steps/step7_fill_triangles.hpp"
#include "verify/certify.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace sdg;

namespace {

struct Crossing {
  // T1 = 0 1 2 in the plane z = 0, T2 = 3 4 5 in the plane x = 2: they meet along
  // x = 2, z = 0, 0 <= y <= 2/3 (T1's edge 01 passes through T2, T2's edge 35
  // through T1). No vertex projects into the other triangle closer than Rule
  // 11 allows (T1's 0 and 1 are 3 away from T2's plane, at most 2 from its edges).
  std::vector<Point3> points = {{-1, 0, 0}, {5, 0, 0}, {2, 3, 0}, {2, -1, -1}, {2, -1, 2}, {2, 4, 2}};
  PointSet set = make_point_set(points, "crossing");
  Params params;

  Step7Result fill(const RuleSet& rules, bool brute, Trace& trace) const {
    Sdg graph(set.size());
    for (std::size_t t : {0, 3})
      for (std::size_t k = 0; k < 3; ++k)
        graph.add_edge(set.canonical_of_input[t + k], set.canonical_of_input[t + (k + 1) % 3], 6);
    return step7_fill_triangles({set, params, brute, rules}, graph, trace);
  }
  Face face(std::size_t a, std::size_t b, std::size_t c) const {
    return canonical_face(set.canonical_of_input[a], set.canonical_of_input[b], set.canonical_of_input[c]);
  }
  verify::Certificate certificate(const std::vector<Face>& faces) const {
    RawMesh mesh{points, {}};
    for (const Face& f : faces) mesh.faces.push_back({set.input_index[f[0]], set.input_index[f[1]], set.input_index[f[2]]});
    return verify::certify(mesh, &points, verify::CheckOptions());
  }
};

const verify::Violation* intersection(const verify::Certificate& c) {
  for (const verify::Violation& v : c.violations)
    if (v.check == "face_intersection") return &v;
  return nullptr;
}

}  // namespace

TEST_CASE("Rule 10 refuses the second of two crossing triangles and without it sdg verify finds their intersection",
          "[ablation]") {
  const Crossing crossing;
  RuleSet without_rule10;
  without_rule10.disable("rule10");
  for (bool brute : {false, true}) {
    Trace trace(true);
    const Step7Result kept = crossing.fill(RuleSet(), brute, trace);
    // T2 first: its pair at 5 encloses 31°, T1's smallest 45°.
    CHECK(kept.faces == std::vector<Face>{crossing.face(3, 4, 5)});
    const auto refusal = std::find_if(trace.decisions().begin(), trace.decisions().end(),
                                      [](const Decision& d) { return d.rule == "rule10"; });
    REQUIRE(refusal != trace.decisions().end());
    for (const Decision& d : trace.decisions())
      if (d.step == 7 && !d.accepted) CHECK((d.rule == "rule10" || d.rule == "face_exists"));
    CHECK(canonical_face(refusal->candidate[0], refusal->candidate[1], refusal->candidate[2]) == crossing.face(0, 1, 2));
    CHECK(refusal->witness_kind == WitnessKind::kFace);
    CHECK(canonical_face(refusal->witness[0], refusal->witness[1], refusal->witness[2]) == crossing.face(3, 4, 5));
    CHECK(intersection(crossing.certificate(kept.faces)) == nullptr);

    Trace ablated_trace;
    const Step7Result both = crossing.fill(without_rule10, brute, ablated_trace);
    CHECK(both.faces.size() == 2);
    const verify::Violation* found = intersection(crossing.certificate(both.faces));
    REQUIRE(found != nullptr);
    CHECK(found->count == 1);
  }
}
