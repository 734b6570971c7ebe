// Step 7's rules and trace lines: the rules the paper names for Step 7
// ("Rules 1, 2, 9, 10, 11, 12, 13 AND p fulfills Rule 14") taken from the
// registry (rules_of_step(7)) and bound to the step's graph, faces and
// indices (step_rules.hpp), and the trace line of each decision
// (docs/spec/step7.md, docs/spec/trace.md).
#include "sdg/steps/step7_filler.hpp"

#include "sdg/graph/trace_numbers.hpp"
#include "sdg/rules/new_edge_rules.hpp"
#include "sdg/rules/rule09_triangle_incidence.hpp"
#include "sdg/rules/rule10_triangle_intersection.hpp"
#include "sdg/rules/rule12_face_pair_angle.hpp"
#include "sdg/rules/rule13_edge_pair_angle.hpp"
#include "sdg/rules/rule14_smoothness.hpp"

#include <array>

namespace sdg::step7 {

// The rules of Step 7 from the registry, in the order of rules_of_step(7):
// the triangle rules bound here, and Rules 1 and 2 as Steps 2, 5 and 6 bind
// them (rules01_02) applied to the closing edge ab of the triangle, only when
// ab is not yet in G (ClosingEdge); under the reading rule02_in_step7 =
// induced_triangle Rule 2 judges the triangle instead. Then the user-defined
// edge rules, on the closing edge, and the user-defined triangle rules.
void Filler::bind_rules() {
  std::vector<BuiltinRule<TriangleCandidate>> builtins = {
      {"rule13",
       [this](const TriangleCandidate& t) {
         if (!rule13_scope_.judges(faces_, t.p, t.a, t.b)) return Verdict::accept();
         return rule13_edge_pair_angle(points_, t.p, t.a, t.b, edgepair_);
       }},
      {"degenerate",
       [this](const TriangleCandidate& t) {
         return collinear(points_[t.p], points_[t.a], points_[t.b]) ? Verdict::reject() : Verdict::accept();
       }},
      {"rule09", [this](const TriangleCandidate& t) { return rule09_triangle_incidence(faces_, t.face); }},
      {"rule12", [this](const TriangleCandidate& t) { return rule12_face_pair_angle(points_, faces_, t.face, facepair_); }},
      {"rule11",
       [this](const TriangleCandidate& t) {
         return kd_ ? rule11_overlaying_faces_indexed(points_, t.face, rule11_, *kd_)
                    : rule11_overlaying_faces_brute(points_, t.face, rule11_);
       }},
      {"rule10",
       [this](const TriangleCandidate& t) {
         return kd_ ? rule10_triangle_intersection_indexed(points_, faces_, t.face, intersection_, face_boxes_)
                    : rule10_triangle_intersection_brute(faces_, t.face, intersection_);
       }},
      {"rule14",
       [this](const TriangleCandidate& t) {
         Verdict v = rule14_smoothness(fans_.fan(t.p), t.a, t.b, context_.brute);
         if (!v.accepted || !rule14_all_corners_) return v;
         for (const auto& [corner, x, y] : {std::array{t.a, t.p, t.b}, std::array{t.b, t.p, t.a}}) {
           Verdict w = rule14_smoothness(fans_.fan_with(corner, y), x, y, context_.brute);
           if (!w.accepted) return w;
         }
         return v;
       }}};
  for (BuiltinRule<TriangleCandidate>& r : lifted<TriangleCandidate>(
           rules01_02(context_, rule01_, overlay_index_.get(), rule02_, kd_ ? &*kd_ : nullptr), ClosingEdge{}))
    if (r.registry_name != "rule02" || !rule02_induced_) builtins.push_back(std::move(r));
  if (rule02_induced_)
    builtins.push_back({"rule02", [this](const TriangleCandidate& t) {
                          return rule02_induced_triangle(points_, t.p, t.a, t.b, rule02_);
                        }});
  rules_ = bind_step_rules(context_.rules, 7, std::move(builtins));
  append_user_rules(context_.rules, context_, 7, context_.rules.edge_rules(), rules_, ClosingEdge{});
  append_user_rules(context_.rules, context_, 7, context_.rules.triangle_rules(), rules_);
  refusals_.assign(rules_.size(), 0);
  bind_closing_attempts();
}

void Filler::record(const EdgePair& e, std::size_t rank, const std::string& rule, const Verdict* refusal,
                    const char* note, bool accepted) {
  if (!trace_.enabled()) return;
  Decision d;
  d.step = 7;
  d.rule = rule;
  d.candidate = {e.p, e.a, e.b};
  d.accepted = accepted;
  d.note = note;
  d.values = {{"angle", approx_angle_degrees(points_[e.a] - points_[e.p], points_[e.b] - points_[e.p])},
              {"rank", double(rank)}};
  if (refusal) {
    d.witness_kind = refusal->witness_kind;
    d.witness = refusal->witness;
  }
  if (accepted) d.values.push_back({"face", double(faces_.faces().size())});
  trace_.record(std::move(d));
}

std::map<std::string, std::size_t> Filler::verdicts() const {
  std::map<std::string, std::size_t> out;
  if (accepted_) out["accepted"] = accepted_;
  if (face_exists_) out["face_exists"] = face_exists_;
  for (std::size_t k = 0; k < rules_.size(); ++k)
    if (refusals_[k]) out[rules_[k].name] += refusals_[k];
  return out;
}

}  // namespace sdg::step7
