// The registry of the paper's rules and definitions (Mencl & Müller present
// them as "an open framework which may be arbitrarily refined ... by
// augmenting the system by further feature detection algorithms, and rules
// based on them"): for each Rule 1–14 and Definition 1–5 its name, paper
// number, title, one-line description, the steps that apply it, the
// parameters it reads, what it cannot run without, whether a step cannot
// run without it, the name its decisions are recorded under in the trace,
// and its forms: the factories that build its test of a step's candidate from
// what the step offers (rule_inputs.hpp). Every step takes its rules, in its
// order of evaluation, from rules_of_step(), built by these factories
// (step_rules.hpp), and their trace names from trace_name(); `sdg rules`
// prints this table (docs/spec/rules.md). A new rule is one row here and one
// name in rules_of_step().
#pragma once

#include "sdg/rules/rule_inputs.hpp"

#include <string>
#include <vector>

namespace sdg {

struct RuleInfo {
  std::string name;                 // "rule01" .. "rule14", "def1" .. "def5" (the --disable NAME)
  std::string trace_name;           // its decisions in Steps 1-6 ("rule01_overlaying_edges"); Step 7 writes `name`
  std::string paper;                // "Rule 1", "Definition 5"
  std::string title;                // "Overlaying Edges Rule"
  std::string description;          // one line
  std::vector<int> steps;           // the steps that apply it
  std::vector<std::string> params;  // the parameters it reads (Params member names)
  std::vector<std::string> needs;   // entries it cannot be evaluated without
  int required_by_step = 0;         // a step that cannot run without it (0: none); it cannot be disabled
  std::string required_because;     // why, when required_by_step != 0
  // Its test of an edge to be added or kept (Steps 2, 4, 5, 6; Step 7 applies
  // it to the closing edge of its triangle), and of Step 7's triangle when the
  // rule judges the triangle itself (an empty test: the edge form judges the
  // closing edge). Null for an entry a step applies within its own search
  // (Rules 5 and 7, the Definitions).
  EdgeTest (*edge_form)(const StepInputs&) = nullptr;
  TriangleTest (*triangle_form)(const StepInputs&) = nullptr;
};

// Rules 1–14, then Definitions 1–5.
const std::vector<RuleInfo>& rule_registry();

// The entry of a name; "rule1" and "rule01" both name Rule 1. nullptr when unknown.
const RuleInfo* find_rule_info(const std::string& name);

// The built-in rules and definitions of step 1..7, in the order the step
// evaluates them (the first that fails is the one recorded in the trace).
// Step 7's list also holds "degenerate", its own refusal of a collinear
// triangle (Definition 5's remark), which is no registry entry and is always on.
const std::vector<std::string>& rules_of_step(int step);

// The name a decision of `name` (a registry name, or a step's own refusal
// such as "degenerate") is recorded under in the trace of `step`: Step 7
// writes the registry name (its verdict counts and the closing pass use it),
// Steps 1-6 the entry's trace_name. A name that is no registry entry is
// written as it is.
std::string trace_name(const std::string& name, int step);

// The Rules (not Definitions) among the registry names `names`, in the
// paper's numbering; names that are no registry entry are left out.
std::vector<std::string> paper_rules_by_number(const std::vector<std::string>& names);

// The entries' paper names: {"rule01", "rule02"} -> {"Rule 1", "Rule 2"}.
std::vector<std::string> paper_names(const std::vector<std::string>& names);

// The Rules `names` as a sentence names them, in the given order: "Rule 5",
// "Rules 5 and 1", "Rules 5, 1 and 2"; "" for none.
std::string rules_in_words(const std::vector<std::string>& names);

// "a", "a and b", "a, b and c"; "" for none.
std::string and_list(const std::vector<std::string>& items);

// "all 14 rules and 5 definitions of the paper", counted from the registry.
std::string all_rules_text();

// The table printed by `sdg rules`.
std::string rules_table();

}  // namespace sdg
