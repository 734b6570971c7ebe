// The sequence SDG(1) .. SDG(k) of the paper, computed up to a requested
// stage, with the time of each step. Stages not yet implemented are refused
// with a clear message instead of being faked.
#pragma once

#include "sdg/context.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/steps/step4_clustering.hpp"

#include <stdexcept>
#include <vector>

namespace sdg {

constexpr int kFinalStage = 7;            // Step 7 produces the mesh
constexpr int kHighestImplementedStage = 6;

struct StageTiming {
  int step;
  double seconds;
};

struct PipelineResult {
  std::vector<Sdg> stages;                // stages[k-1] = SDG(k)
  std::vector<StageTiming> timings;
  Features features;                      // rings and paths of Step 3 (when upto >= 3)
  Clustering clustering;                  // Step 4: object counts, separated rings (when upto >= 4)
};

class NotImplementedStage : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws NotImplementedStage when upto > kHighestImplementedStage.
PipelineResult run_pipeline(const Context& context, int upto, Trace& trace);

}  // namespace sdg
