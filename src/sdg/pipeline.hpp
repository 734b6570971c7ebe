// The sequence SDG(1) .. SDG(6) of the paper and Step 7's triangle set,
// computed up to a requested stage, with the time of each step.
#pragma once

#include "sdg/context.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/steps/step4_clustering.hpp"

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sdg {

constexpr int kFinalStage = 7;            // Step 7 produces the mesh

struct StageTiming {
  int step;
  double seconds;
  std::size_t edges;  // of SDG(step)
};

// Which graphs run_pipeline keeps: every SDG(k) (stage pictures, fixtures,
// explanations), or only the last one (a plain reconstruction: each stage is a
// full graph, and at 10^6 points the earlier ones cost gigabytes).
enum class KeepStages { kAll, kLast };

struct PipelineResult {
  std::vector<Sdg> stages;                // kAll: stages[k-1] = SDG(k); kLast: SDG(upto) only
  std::vector<StageTiming> timings;       // one per step 1 .. upto
  Features features;                      // rings and paths of Step 3 (when upto >= 3)
  Clustering clustering;                  // Step 4: object counts, separated rings (when upto >= 4)
  std::vector<Face> faces;                // Step 7: the triangle set FT (when upto == 7)
  std::size_t step7_pairs_considered = 0;
  std::map<std::string, std::size_t> step7_verdicts;  // Step 7: edge pairs per verdict
};

// Called with (step, fraction done in [0, 1]) at the start of each step (0, no
// timing), by Step 7 as it goes, and at the end of each step (1, with the
// step's timing, already recorded in PipelineResult::timings).
using Progress = std::function<void(int step, double fraction, const StageTiming* finished)>;

// Computes SDG(1) .. SDG(upto) with the rule set of the context; throws
// std::invalid_argument unless 1 <= upto <= 7 and the rule set passes RuleSet::check().
// The first decision of the trace (step 0, rule "rule_set") names the rule set.
PipelineResult run_pipeline(const Context& context, int upto, Trace& trace, const Progress& progress = {},
                            KeepStages keep = KeepStages::kAll);

}  // namespace sdg
