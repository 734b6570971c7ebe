#include "sdg/pipeline.hpp"

#include "sdg/io/point_extent.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/steps/step2_leaf_extension.hpp"
#include "sdg/steps/step3_features.hpp"
#include "sdg/steps/step4_clustering.hpp"
#include "sdg/steps/step5_path_connection.hpp"
#include "sdg/steps/step6_associated_edges.hpp"
#include "sdg/steps/step7_fill_triangles.hpp"

#include <chrono>
#include <string>

namespace sdg {

PipelineResult run_pipeline(const Context& given, int upto, Trace& trace, const Progress& progress,
                            KeepStages keep) {
  // Huge or tiny coordinates are computed scaled (io/point_extent.hpp): the
  // same decisions (every rule is invariant under scaling), on short numbers
  // with the double filters in range. A user rule may read absolute lengths,
  // so then nothing is scaled.
  const Rational factor =
      given.rescale && given.rules.user_rules().empty() ? rescaling_factor(given.points.points) : Rational(1);
  const bool scale = factor != 1;
  const PointSet scaled = scale ? scaled_point_set(given.points, factor) : PointSet{};
  const Context context{scale ? scaled : given.points, given.params, given.brute, given.rules, given.threads,
                        given.readings, given.rescale};
  if (upto < 1 || upto > kFinalStage)
    throw std::invalid_argument("--upto must lie in 1.." + std::to_string(kFinalStage));
  context.rules.check();
  Decision rule_set;  // the first line of every trace: which rules produced this result
  rule_set.step = 0;
  rule_set.rule = "rule_set";
  rule_set.accepted = true;
  rule_set.note = context.rules.summary();
  if (!context.readings.is_legacy()) {
    rule_set.profile = context.readings.profile_name();
    rule_set.readings = context.readings.values();
  }
  trace.record(std::move(rule_set));
  PipelineResult result;
  auto timed = [&](int step, auto compute) {
    if (progress) progress(step, 0, nullptr);
    const auto start = std::chrono::steady_clock::now();
    Sdg stage = compute();
    if (keep == KeepStages::kLast) result.stages.clear();
    result.stages.push_back(std::move(stage));
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    result.timings.push_back({step, elapsed.count(), result.stages.back().edge_count()});
    if (progress) progress(step, 1, &result.timings.back());
  };
  // The previous stage as the next step's input: moved when it is not kept.
  auto previous = [&]() -> Sdg {
    if (keep == KeepStages::kLast) return std::move(result.stages.back());
    return result.stages.back();
  };
  timed(1, [&] { return step1_emst(context, trace); });
  if (upto >= 2) timed(2, [&] { return step2_leaf_extension(context, previous(), trace); });
  if (upto >= 3) timed(3, [&] { return step3_features(context, previous(), result.features, trace); });
  if (upto >= 4) timed(4, [&] { return step4_clustering(context, previous(), result.features, result.clustering, trace); });
  if (upto >= 5) timed(5, [&] { return step5_path_connection(context, previous(), result.features, trace); });
  if (upto >= 6)
    timed(6, [&] { return step6_associated_edges(context, previous(), result.features, result.clustering, trace); });
  if (upto >= 7)
    timed(7, [&] {
      Step7Result filled = step7_fill_triangles(context, previous(), trace, [&](double fraction) {
        if (progress) progress(7, fraction, nullptr);
      });
      result.faces = std::move(filled.faces);
      result.step7_pairs_considered = filled.pairs_considered;
      result.step7_verdicts = std::move(filled.verdicts);
      return std::move(filled.graph);
    });
  return result;
}

}  // namespace sdg
