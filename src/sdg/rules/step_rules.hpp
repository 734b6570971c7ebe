// How a step takes its rules from the registry (registry.hpp): it names the
// built-in tests it can apply — registry name, the name a refusal is
// recorded under, the test bound to the step's indices — and gets back the
// enabled ones in the order of rules_of_step(step), followed by the enabled
// user-defined rules registered for the step (rule_set.hpp), bound to the
// context. The step then asks first_failure() for each candidate.
#pragma once

#include "sdg/rules/registry.hpp"
#include "sdg/rules/rule_set.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sdg {

template <class Candidate>
struct BuiltinRule {
  std::string registry_name;  // "rule01"
  StepRule<Candidate> rule;   // recorded name and test
};

// The enabled built-ins in the order of rules_of_step(step). Throws
// std::logic_error when a built-in is not one of rules_of_step(step).
template <class Candidate>
StepRules<Candidate> bind_step_rules(const RuleSet& set, int step, std::vector<BuiltinRule<Candidate>> builtins) {
  const std::vector<std::string>& order = rules_of_step(step);
  StepRules<Candidate> out;
  for (const BuiltinRule<Candidate>& b : builtins)
    if (std::find(order.begin(), order.end(), b.registry_name) == order.end())
      throw std::logic_error(b.registry_name + " is not registered for Step " + std::to_string(step));
  for (const std::string& name : order)
    for (BuiltinRule<Candidate>& b : builtins)
      if (b.registry_name == name && set.enabled(name)) out.push_back(std::move(b.rule));
  return out;
}

// Appends the enabled user-defined rules registered for `step`, in the order
// they were added, bound to the context (which must outlive `out`).
template <class Candidate, class UserFunction>
void append_user_rules(const RuleSet& set, const RuleContext& context, int step,
                       const std::vector<UserRule<UserFunction>>& user, StepRules<Candidate>& out) {
  for (const UserRule<UserFunction>& u : user) {
    if (!set.enabled(u.name) || std::find(u.steps.begin(), u.steps.end(), step) == u.steps.end()) continue;
    const UserFunction& f = u.rule;
    out.push_back({u.name, [&context, &f](const Candidate& c) { return f(context, c); }});
  }
}

// The built-ins, then the user-defined rules of the step.
template <class Candidate, class UserFunction>
StepRules<Candidate> bind_step_rules(const RuleSet& set, const RuleContext& context, int step,
                                     std::vector<BuiltinRule<Candidate>> builtins,
                                     const std::vector<UserRule<UserFunction>>& user) {
  StepRules<Candidate> out = bind_step_rules(set, step, std::move(builtins));
  append_user_rules(set, context, step, user, out);
  return out;
}

}  // namespace sdg
