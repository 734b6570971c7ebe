// How a step takes its rules from the registry (registry.hpp): for each name
// of rules_of_step(step), in that order, the enabled entry's form built by
// its factory from what the step offers (rule_inputs.hpp), under
// trace_name(name, step); then the enabled user-defined rules registered for
// the step (rule_set.hpp), bound to the context. The step then asks
// first_failure() for each candidate. A step names no rule itself, except
// its own refusals that are no registry entry (Step 7's "degenerate").
//
// A rule written for one candidate applies to another through a lift, which
// gives the rule's candidate or nothing (then the rule holds): Step 7 applies
// the edge forms (Rules 1 and 2, user-defined edge rules) to the closing edge
// of its triangle (ClosingEdge, new_edge_rules.hpp).
#pragma once

#include "sdg/rules/registry.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/rules/rule_set.hpp"

#include <string>
#include <utility>
#include <vector>

namespace sdg {

// `test` applied to lift(c): the rule holds where the lift gives nothing
// (a null pointer or an empty optional).
template <class Candidate, class Test, class Lift>
std::function<Verdict(const Candidate&)> lifted(Test test, Lift lift) {
  return [test = std::move(test), lift = std::move(lift)](const Candidate& c) {
    const auto x = lift(c);
    return x ? test(*x) : Verdict::accept();
  };
}

// Steps 2, 4, 5 and 6: the enabled entries of rules_of_step(inputs.step) that
// have an edge form, then the enabled user-defined edge rules of the step.
StepRules<EdgeCandidate> edge_rules_of_step(const StepInputs& inputs);

// Step 7: for each name of rules_of_step(7), the step's own refusal of that
// name in `own` (always on), or the enabled entry's triangle form, or its
// edge form applied to the closing edge; then the enabled user-defined edge
// rules of Step 7 on the closing edge, then the user-defined triangle rules.
// Throws std::logic_error when `own` holds a name that is a registry entry or
// not one of rules_of_step(7).
StepRules<TriangleCandidate> triangle_rules_of_step(const StepInputs& inputs,
                                                    const std::vector<StepRule<TriangleCandidate>>& own);

// The registry entries among `rules` that are Rules of the paper (not
// Definitions), in the paper's numbering: what a step's note says holds.
template <class Candidate>
std::vector<std::string> paper_rules_in(const StepRules<Candidate>& rules) {
  std::vector<std::string> names;
  for (const StepRule<Candidate>& r : rules)
    if (r.entry) names.push_back(r.entry->name);
  return paper_rules_by_number(names);
}

}  // namespace sdg
