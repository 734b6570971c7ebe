// The rule set a run uses (docs/spec/rules.md): which of the paper's rules and
// definitions (registry.hpp) are enabled, and the user-defined rules added
// through the library — the extension point of the paper's "open framework".
//
// A user-defined rule has the shape of the built-in ones: it looks at a
// candidate and returns Verdict::accept() or the witness that rejects it.
//   EdgeRule      a candidate edge: one to be inserted (Steps 2, 5, 6 and the
//                 closing edge of a Step 7 triangle when it is not yet in the
//                 graph) or one of SDG(3) that Step 4 keeps (rejected: deleted).
//   TriangleRule  Step 7's edge pair (p; a, b) and its triangle pab.
// A step evaluates its built-in rules first, in the order of rules_of_step(),
// then the user-defined rules registered for it, in the order they were added;
// the first that rejects is recorded in the trace under its name.
//
//   sdg::RuleSet rules;
//   rules.disable("rule13");                               // no border detection
//   rules.add_edge_rule({"max_edge_length", "edges of at most 1/10", {2, 5, 6, 7},
//                        [](const sdg::RuleContext& c, const sdg::EdgeCandidate& e) { ... }});
//   sdg::Options options;  options.rules = rules;  sdg::reconstruct(points, params, options);
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/core/face_set.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/graph/sdg.hpp"

#include <array>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sdg {

struct EdgeCandidate {
  int step;                                 // 2, 4, 5, 6 or 7
  const Sdg& graph;                         // the current graph (Step 4: SDG(3), containing the edge)
  EdgeKey edge;                             // (smaller, larger) canonical point index
  // Step 6: the other new side of the quadrilateral, inserted together with this one.
  std::optional<EdgeKey> partner;
};

struct TriangleCandidate {
  const Sdg& graph;                          // G, without the closing edge ab when it is new
  const FaceSet& faces;                      // the triangles FT inserted so far
  std::size_t p, a, b;                       // the edge pair pa, pb at p (a < b)
  std::array<std::size_t, 3> face;           // the triangle pab, sorted
};

using EdgeRule = std::function<Verdict(const RuleContext&, const EdgeCandidate&)>;
using TriangleRule = std::function<Verdict(const RuleContext&, const TriangleCandidate&)>;

template <class Rule>
struct UserRule {
  std::string name;         // recorded in the trace; must not name a built-in rule
  std::string description;  // one line
  std::vector<int> steps;   // EdgeRule: some of 2, 4, 5, 6, 7; TriangleRule: 7
  Rule rule;
};

class RuleSet {
 public:
  // Every rule and definition of the paper enabled, no user-defined rules.
  RuleSet() = default;

  // Disables a built-in entry (registry name, "rule1" or "rule01") or a user
  // rule; "all" disables every built-in entry that no step requires. Throws
  // std::invalid_argument for an unknown name or an entry a step requires.
  void disable(const std::string& name);
  // Enables it again ("all": every built-in entry). Throws for an unknown name.
  void enable(const std::string& name);
  bool enabled(const std::string& name) const;

  // Throws std::invalid_argument for a name already in use or a step it cannot apply to.
  void add_edge_rule(UserRule<EdgeRule> rule);
  void add_triangle_rule(UserRule<TriangleRule> rule);
  const std::vector<UserRule<EdgeRule>>& edge_rules() const { return edge_rules_; }
  const std::vector<UserRule<TriangleRule>>& triangle_rules() const { return triangle_rules_; }

  // Throws std::invalid_argument when an enabled entry needs a disabled one
  // (e.g. Rule 14 without Definition 5 or Rule 9).
  void check() const;

  // The disabled names (built-in in registry order, then user rules), and the
  // enabled user rules in order of registration.
  std::vector<std::string> disabled() const;
  std::vector<std::string> user_rules() const;
  bool is_default() const { return disabled_.empty() && edge_rules_.empty() && triangle_rules_.empty(); }
  // One line: "all 14 rules and 5 definitions of the paper", or "without rule13; with max_edge_length".
  std::string summary() const;

 private:
  std::string known(const std::string& name) const;  // the canonical name; throws when unknown
  std::set<std::string> disabled_;
  std::vector<UserRule<EdgeRule>> edge_rules_;
  std::vector<UserRule<TriangleRule>> triangle_rules_;
};

struct RuleInfo;  // registry.hpp

// One rule as a step applies it: the name its refusals are recorded under,
// its test, and the registry entry it was built from (null for a step's own
// refusal and for a user-defined rule).
template <class Candidate>
struct StepRule {
  std::string name;
  std::function<Verdict(const Candidate&)> test;
  const RuleInfo* entry = nullptr;
};

template <class Candidate>
using StepRules = std::vector<StepRule<Candidate>>;

// The first rule of `rules` that rejects the candidate (nullptr and accept when all hold).
template <class Candidate>
std::pair<const StepRule<Candidate>*, Verdict> first_failure(const StepRules<Candidate>& rules,
                                                            const Candidate& candidate) {
  for (const StepRule<Candidate>& r : rules) {
    Verdict v = r.test(candidate);
    if (!v.accepted) return {&r, std::move(v)};
  }
  return {nullptr, Verdict::accept()};
}

}  // namespace sdg
