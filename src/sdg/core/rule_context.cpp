#include "sdg/core/rule_context.hpp"

#include "sdg/exact/enclosed_points.hpp"

#include <mutex>
#include <optional>

namespace sdg {

struct RuleContext::Enclosures {
  std::once_flag built;
  std::optional<EnclosedPoints> table;
};

RuleContext::RuleContext(const PointSet& points, const Params& params, bool brute)
    : points(points), params(params), brute(brute), enclosures_(std::make_shared<Enclosures>()) {}

const EnclosedPoints& RuleContext::enclosed() const {
  std::call_once(enclosures_->built, [this] { enclosures_->table.emplace(points.points); });
  return *enclosures_->table;
}

}  // namespace sdg
