#include "sdg/rules/step_rules.hpp"

#include "sdg/rules/new_edge_rules.hpp"

#include <algorithm>
#include <stdexcept>

namespace sdg {
namespace {

// Appends the enabled user-defined rules registered for the step, in the
// order they were added, bound to the context and applied to lift(candidate).
template <class Candidate, class UserFunction, class Lift>
void append_user_rules(const StepInputs& inputs, const std::vector<UserRule<UserFunction>>& user,
                       StepRules<Candidate>& out, const Lift& lift) {
  const RuleContext& context = inputs.context;
  for (const UserRule<UserFunction>& u : user) {
    if (!inputs.rules.enabled(u.name) || std::find(u.steps.begin(), u.steps.end(), inputs.step) == u.steps.end())
      continue;
    const UserFunction& f = u.rule;
    out.push_back({u.name, lifted<Candidate>([&context, &f](const auto& c) { return f(context, c); }, lift), nullptr});
  }
}

struct SameCandidate {
  const EdgeCandidate* operator()(const EdgeCandidate& c) const { return &c; }
  const TriangleCandidate* operator()(const TriangleCandidate& t) const { return &t; }
};

}  // namespace

StepRules<EdgeCandidate> edge_rules_of_step(const StepInputs& inputs) {
  StepRules<EdgeCandidate> out;
  for (const std::string& name : rules_of_step(inputs.step)) {
    const RuleInfo* entry = find_rule_info(name);
    if (entry && entry->edge_form && inputs.rules.enabled(name))
      out.push_back({trace_name(name, inputs.step), entry->edge_form(inputs), entry});
  }
  append_user_rules(inputs, inputs.rules.edge_rules(), out, SameCandidate{});
  return out;
}

StepRules<TriangleCandidate> triangle_rules_of_step(const StepInputs& inputs,
                                                    const std::vector<StepRule<TriangleCandidate>>& own) {
  const std::vector<std::string>& order = rules_of_step(inputs.step);
  for (const StepRule<TriangleCandidate>& r : own)
    if (find_rule_info(r.name) || std::find(order.begin(), order.end(), r.name) == order.end())
      throw std::logic_error(r.name + " is no refusal of Step " + std::to_string(inputs.step) + " of its own");
  StepRules<TriangleCandidate> out;
  for (const std::string& name : order) {
    const auto mine = std::find_if(own.begin(), own.end(), [&](const auto& r) { return r.name == name; });
    if (mine != own.end()) {
      out.push_back(*mine);
      continue;
    }
    const RuleInfo* entry = find_rule_info(name);
    if (!entry || !inputs.rules.enabled(name)) continue;
    TriangleTest test = entry->triangle_form ? entry->triangle_form(inputs) : TriangleTest();
    if (!test && entry->edge_form) test = lifted<TriangleCandidate>(entry->edge_form(inputs), ClosingEdge{});
    if (test) out.push_back({trace_name(name, inputs.step), std::move(test), entry});
  }
  append_user_rules(inputs, inputs.rules.edge_rules(), out, ClosingEdge{});
  append_user_rules(inputs, inputs.rules.triangle_rules(), out, SameCandidate{});
  return out;
}

}  // namespace sdg
