// Step 7's rules and trace lines: the rules the paper names for Step 7
// ("Rules 1, 2, 9, 10, 11, 12, 13 AND p fulfills Rule 14") taken from the
// registry (rules_of_step(7)) and bound to the step's graph, faces and
// indices, and the trace line of each decision (docs/spec/step7.md,
// docs/spec/trace.md).
#include "sdg/steps/step7_filler.hpp"

#include "sdg/graph/trace_numbers.hpp"
#include "sdg/rules/rule09_triangle_incidence.hpp"
#include "sdg/rules/rule10_triangle_intersection.hpp"
#include "sdg/rules/rule12_face_pair_angle.hpp"
#include "sdg/rules/rule13_edge_pair_angle.hpp"
#include "sdg/rules/rule14_smoothness.hpp"

#include <algorithm>
#include <array>
#include <optional>

namespace sdg::step7 {

// The rules of Step 7 from the registry, cheapest first (rules_of_step(7)):
// 13, degenerate, 9, 12, 1, 2, 11, 10, 14; Rules 1 and 2 and the user-defined
// edge rules judge the closing edge ab, and only when it is not yet in G
// (pa, pb are); then the user-defined triangle rules.
void Filler::bind_rules() {
  auto closing_is_old = [this](const TriangleCandidate& t) { return graph_.has_edge(t.a, t.b); };
  rules_ = bind_step_rules<TriangleCandidate>(
      context_.rules, 7,
      {{"rule13",
        {"rule13",
         [this](const TriangleCandidate& t) {
           if (!rule13_scope_.judges(faces_, t.p, t.a, t.b)) return Verdict::accept();
           return rule13_edge_pair_angle(points_, t.p, t.a, t.b, edgepair_);
         }}},
       {"degenerate",
        {"degenerate",
         [this](const TriangleCandidate& t) {
           return collinear(points_[t.p], points_[t.a], points_[t.b]) ? Verdict::reject() : Verdict::accept();
         }}},
       {"rule09", {"rule09", [this](const TriangleCandidate& t) { return rule09_triangle_incidence(faces_, t.face); }}},
       {"rule12",
        {"rule12",
         [this](const TriangleCandidate& t) { return rule12_face_pair_angle(points_, faces_, t.face, facepair_); }}},
       {"rule01",
        {"rule01",
         [this, closing_is_old](const TriangleCandidate& t) {
           if (closing_is_old(t)) return Verdict::accept();
           return rule01_overlaying_edges(context_, graph_, edge_key(t.a, t.b), rule01_,
                                          edge_boxes_ ? &*edge_boxes_ : nullptr);
         }}},
       {"rule02",
        {"rule02",
         [this, closing_is_old](const TriangleCandidate& t) {
           if (rule02_induced_) return rule02_induced_triangle(points_, t.p, t.a, t.b, rule02_);
           if (closing_is_old(t)) return Verdict::accept();
           return rule02_in_reading(context_, graph_, edge_key(t.a, t.b), rule02_, kd_ ? &*kd_ : nullptr);
         }}},
       {"rule11",
        {"rule11",
         [this](const TriangleCandidate& t) {
           return kd_ ? rule11_overlaying_faces_indexed(points_, t.face, rule11_, *kd_)
                      : rule11_overlaying_faces_brute(points_, t.face, rule11_);
         }}},
       {"rule10",
        {"rule10",
         [this](const TriangleCandidate& t) {
           return kd_ ? rule10_triangle_intersection_indexed(points_, faces_, t.face, intersection_, face_boxes_)
                      : rule10_triangle_intersection_brute(faces_, t.face, intersection_);
         }}},
       {"rule14",
        {"rule14",
         [this](const TriangleCandidate& t) {
           Verdict v = rule14_smoothness(fans_.fan(t.p), t.a, t.b, context_.brute);
           if (!v.accepted || !rule14_all_corners_) return v;
           for (const auto& [corner, x, y] : {std::array{t.a, t.p, t.b}, std::array{t.b, t.p, t.a}}) {
             Verdict w = rule14_smoothness(fans_.fan_with(corner, y), x, y, context_.brute);
             if (!w.accepted) return w;
           }
           return v;
         }}}});
  for (const UserRule<EdgeRule>& u : context_.rules.edge_rules()) {
    if (!context_.rules.enabled(u.name) || std::find(u.steps.begin(), u.steps.end(), 7) == u.steps.end()) continue;
    const EdgeRule& f = u.rule;
    rules_.push_back({u.name, [this, closing_is_old, &f](const TriangleCandidate& t) {
                        if (closing_is_old(t)) return Verdict::accept();
                        return f(context_, EdgeCandidate{7, graph_, edge_key(t.a, t.b), std::nullopt});
                      }});
  }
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
