// How a step takes its rules from the registry (registry.hpp): it names the
// built-in tests it can apply — registry name and the test bound to the
// step's indices — and gets back the enabled ones in the order of
// rules_of_step(step), each under its trace_name(name, step), followed by the
// enabled user-defined rules registered for the step (rule_set.hpp), bound to
// the context. The step then asks first_failure() for each candidate.
//
// A rule written for one candidate applies to another through a lift, which
// gives the rule's candidate or nothing (then the rule holds): Step 7 applies
// the edge rules (Rules 1 and 2, user-defined edge rules) to the closing edge
// of its triangle (closing_edge, new_edge_rules.hpp).
#pragma once

#include "sdg/rules/registry.hpp"
#include "sdg/rules/rule_set.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sdg {

template <class Candidate>
struct BuiltinRule {
  std::string registry_name;                    // "rule01"
  std::function<Verdict(const Candidate&)> test;
};

// The identity lift: a rule applied to the step's own candidate.
struct SameCandidate {
  template <class Candidate>
  const Candidate* operator()(const Candidate& c) const { return &c; }
};

// `test` applied to lift(c): the rule holds where the lift gives nothing
// (a null pointer or an empty optional).
template <class Candidate, class Test, class Lift>
std::function<Verdict(const Candidate&)> lifted(Test test, Lift lift) {
  return [test = std::move(test), lift = std::move(lift)](const Candidate& c) {
    const auto x = lift(c);
    return x ? test(*x) : Verdict::accept();
  };
}

// The built-ins of another candidate form, applied through `lift`.
template <class Candidate, class From, class Lift>
std::vector<BuiltinRule<Candidate>> lifted(std::vector<BuiltinRule<From>> builtins, const Lift& lift) {
  std::vector<BuiltinRule<Candidate>> out;
  for (BuiltinRule<From>& b : builtins) out.push_back({b.registry_name, lifted<Candidate>(std::move(b.test), lift)});
  return out;
}

// The enabled built-ins in the order of rules_of_step(step), under their
// trace names. Throws std::logic_error when a built-in is not one of
// rules_of_step(step).
template <class Candidate>
StepRules<Candidate> bind_step_rules(const RuleSet& set, int step, std::vector<BuiltinRule<Candidate>> builtins) {
  const std::vector<std::string>& order = rules_of_step(step);
  StepRules<Candidate> out;
  for (const BuiltinRule<Candidate>& b : builtins)
    if (std::find(order.begin(), order.end(), b.registry_name) == order.end())
      throw std::logic_error(b.registry_name + " is not registered for Step " + std::to_string(step));
  for (const std::string& name : order)
    for (BuiltinRule<Candidate>& b : builtins)
      if (b.registry_name == name && set.enabled(name)) out.push_back({trace_name(name, step), std::move(b.test)});
  return out;
}

// Appends the enabled user-defined rules registered for `step`, in the order
// they were added, bound to the context (which must outlive `out`) and
// applied to lift(candidate).
template <class Candidate, class UserFunction, class Lift = SameCandidate>
void append_user_rules(const RuleSet& set, const RuleContext& context, int step,
                       const std::vector<UserRule<UserFunction>>& user, StepRules<Candidate>& out,
                       const Lift& lift = Lift{}) {
  for (const UserRule<UserFunction>& u : user) {
    if (!set.enabled(u.name) || std::find(u.steps.begin(), u.steps.end(), step) == u.steps.end()) continue;
    const UserFunction& f = u.rule;
    out.push_back({u.name, lifted<Candidate>([&context, &f](const auto& c) { return f(context, c); }, lift)});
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
