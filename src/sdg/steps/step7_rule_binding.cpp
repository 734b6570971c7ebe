// Step 7's rules and trace lines: the rules the paper names for Step 7
// ("Rules 1, 2, 9, 10, 11, 12, 13 AND p fulfills Rule 14") taken from the
// registry (rules_of_step(7)) and bound to the step's graph, faces and
// indices (step_rules.hpp), and the trace line of each decision
// (docs/spec/step7.md, docs/spec/trace.md).
#include "sdg/steps/step7_filler.hpp"

#include "sdg/graph/trace_numbers.hpp"

namespace sdg::step7 {

// The rules of Step 7 from the registry, in the order of rules_of_step(7),
// built from the step's graph, faces and indices (step_rules.hpp), with the
// step's own refusal of a collinear triangle: the triangle rules judge pab,
// the edge rules (Rules 1 and 2 as Steps 2, 5 and 6 apply them, the
// user-defined edge rules) its closing edge ab while ab is not in G.
void Filler::bind_rules() {
  StepInputs inputs{7, context_, context_.rules, context_.readings, graph_};
  inputs.points_index = kd_ ? &*kd_ : nullptr;
  inputs.rule01_index = &overlay_index_;
  inputs.face_boxes = kd_ ? &face_boxes_ : nullptr;
  inputs.intersection = &intersection_;
  inputs.fans = &fans_;
  const std::vector<StepRule<TriangleCandidate>> own = {
      {"degenerate",
       [this](const TriangleCandidate& t) {
         return collinear(points_, t.p, t.a, t.b) ? Verdict::reject() : Verdict::accept();
       },
       nullptr}};
  rules_ = triangle_rules_of_step(inputs, own);
  refusals_.assign(rules_.size(), 0);
  bind_closing_attempts();
  if (context_.readings.is("def5_completion", "admitted_triangles"))
    fans_.set_admits([this](std::size_t p, std::size_t x, std::size_t y) { return admitted_before_rule14(p, x, y); });
}

// The rules before Rule 14 in the step's order (the paper's Rules 1, 2, 9-13,
// the degeneracy test, user-defined edge rules on the closing edge): the
// candidate that Rule 14 judges has just passed them, so it is admitted.
bool Filler::admitted_before_rule14(std::size_t p, std::size_t x, std::size_t y) const {
  const StepRules<TriangleCandidate>& rules = closing_rules_ ? *closing_rules_ : rules_;
  const TriangleCandidate t{graph_, faces_, p, x, y, canonical_face(p, x, y)};
  for (const StepRule<TriangleCandidate>& r : rules) {
    if (r.name == "rule14") return true;
    if (!r.test(t).accepted) return false;
  }
  return true;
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
    if (rule == "rule14" && refusal->witness_kind == WitnessKind::kPoint)
      d.def5_excluded = fans_.excluded_at(refusal->witness[0]);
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
