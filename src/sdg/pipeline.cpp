#include "sdg/pipeline.hpp"

#include "sdg/steps/step1_emst.hpp"

#include <chrono>
#include <string>

namespace sdg {

PipelineResult run_pipeline(const Context& context, int upto, Trace& trace) {
  if (upto < 1 || upto > kFinalStage)
    throw std::invalid_argument("--upto must lie in 1.." + std::to_string(kFinalStage));
  if (upto > kHighestImplementedStage)
    throw NotImplementedStage("stage " + std::to_string(upto) + " is not implemented yet; the highest stage this " +
                              "version computes is " + std::to_string(kHighestImplementedStage) + " (use --upto " +
                              std::to_string(kHighestImplementedStage) + ")");
  PipelineResult result;
  const auto start = std::chrono::steady_clock::now();
  result.stages.push_back(step1_emst(context, trace));
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  result.timings.push_back({1, elapsed.count()});
  return result;
}

}  // namespace sdg
