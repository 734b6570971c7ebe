#include "sdg/steps/context.hpp"

#include "sdg/exact/enclosed_points.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <mutex>
#include <optional>
#include <utility>

namespace sdg {

struct Context::SharedPointIndex {
  std::once_flag built;
  std::optional<PointKdTree> tree;
};

Context::Context(const PointSet& points, const Params& params, bool brute, RuleSet rules, unsigned threads,
                 ReadingSet readings, bool rescale)
    : RuleContext{points, params, brute},
      rules(std::move(rules)),
      threads(threads),
      readings(std::move(readings)),
      rescale(rescale),
      point_index_(std::make_shared<SharedPointIndex>()) {}

const PointKdTree* Context::point_index() const {
  if (brute) return nullptr;
  std::call_once(point_index_->built, [this] { point_index_->tree.emplace(enclosed().boxes()); });
  return &*point_index_->tree;
}

}  // namespace sdg
