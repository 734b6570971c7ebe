#include "sdg/rules/rule_set.hpp"

#include "sdg/rules/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace sdg {

std::string RuleSet::known(const std::string& name) const {
  if (const RuleInfo* r = find_rule_info(name)) return r->name;
  for (const auto& u : edge_rules_)
    if (u.name == name) return name;
  for (const auto& u : triangle_rules_)
    if (u.name == name) return name;
  throw std::invalid_argument("unknown rule '" + name + "' (see `sdg rules`)");
}

void RuleSet::disable(const std::string& name) {
  if (name == "all") {
    for (const RuleInfo& r : rule_registry())
      if (r.required_by_step == 0) disabled_.insert(r.name);
    return;
  }
  const std::string key = known(name);
  if (const RuleInfo* r = find_rule_info(key); r && r->required_by_step != 0)
    throw std::invalid_argument(key + " (" + r->paper + ") cannot be disabled: Step " +
                                std::to_string(r->required_by_step) + " cannot run without it (" +
                                r->required_because + ")");
  disabled_.insert(key);
}

void RuleSet::enable(const std::string& name) {
  if (name == "all") {
    for (const RuleInfo& r : rule_registry()) disabled_.erase(r.name);
    return;
  }
  disabled_.erase(known(name));
}

bool RuleSet::enabled(const std::string& name) const {
  const RuleInfo* r = find_rule_info(name);
  return disabled_.count(r ? r->name : name) == 0;
}

namespace {

template <class Rule>
void check_new(const RuleSet& set, const UserRule<Rule>& rule, const std::vector<int>& allowed) {
  if (rule.name.empty() || rule.name == "all" || find_rule_info(rule.name))
    throw std::invalid_argument("a user-defined rule needs a name of its own, not '" + rule.name + "'");
  auto taken = [&](const auto& list) {
    for (const auto& u : list)
      if (u.name == rule.name) throw std::invalid_argument("a user-defined rule '" + rule.name + "' exists already");
  };
  taken(set.edge_rules());
  taken(set.triangle_rules());
  if (rule.steps.empty()) throw std::invalid_argument("user-defined rule '" + rule.name + "': no step given");
  for (int s : rule.steps)
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
      throw std::invalid_argument("user-defined rule '" + rule.name + "' cannot apply to Step " + std::to_string(s));
  if (!rule.rule) throw std::invalid_argument("user-defined rule '" + rule.name + "' has no function");
}

}  // namespace

void RuleSet::add_edge_rule(UserRule<EdgeRule> rule) {
  check_new(*this, rule, {2, 4, 5, 6, 7});
  edge_rules_.push_back(std::move(rule));
}

void RuleSet::add_triangle_rule(UserRule<TriangleRule> rule) {
  check_new(*this, rule, {7});
  triangle_rules_.push_back(std::move(rule));
}

void RuleSet::check() const {
  for (const RuleInfo& r : rule_registry()) {
    if (!enabled(r.name)) continue;
    for (const std::string& need : r.needs)
      if (!enabled(need))
        throw std::invalid_argument(r.name + " (" + r.paper + ") cannot run without " + need + " (" +
                                    find_rule_info(need)->paper + "): disable " + r.name + " as well, or keep " +
                                    need);
  }
}

std::vector<std::string> RuleSet::disabled() const {
  std::vector<std::string> out;
  for (const RuleInfo& r : rule_registry())
    if (disabled_.count(r.name)) out.push_back(r.name);
  for (const std::string& name : disabled_)
    if (!find_rule_info(name)) out.push_back(name);
  return out;
}

std::vector<std::string> RuleSet::user_rules() const {
  std::vector<std::string> out;
  for (const auto& u : edge_rules_)
    if (enabled(u.name)) out.push_back(u.name);
  for (const auto& u : triangle_rules_)
    if (enabled(u.name)) out.push_back(u.name);
  return out;
}

std::string RuleSet::summary() const {
  const std::vector<std::string> off = disabled(), extra = user_rules();
  if (off.empty() && extra.empty()) return all_rules_text();
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::string s;
  if (!off.empty()) s = "without " + join(off);
  if (!extra.empty()) s += (s.empty() ? "" : "; ") + std::string("with ") + join(extra);
  return s;
}

}  // namespace sdg
