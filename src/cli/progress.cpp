#include "cli/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <numeric>

namespace sdg::cli {

ProgressStyle progress_style_for_stderr(bool quiet) {
  if (quiet) return ProgressStyle::kQuiet;
  return isatty(STDERR_FILENO) ? ProgressStyle::kBar : ProgressStyle::kLines;
}

const char* step_name(int step) {
  static const char* const names[] = {"EMST",           "leaf extension",   "rings and paths", "clustering",
                                      "path connection", "associated edges", "triangle filling"};
  return step >= 1 && step <= kFinalStage ? names[step - 1] : "?";
}

ProgressDisplay::ProgressDisplay(ProgressStyle style, std::string command, std::string unit,
                                 std::vector<std::string> phases, std::vector<double> weights)
    : style_(style),
      command_(std::move(command)),
      unit_(std::move(unit)),
      phases_(std::move(phases)),
      weights_(std::move(weights)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressDisplay::update(std::size_t index, double fraction) {
  if (style_ == ProgressStyle::kBar) draw(index, fraction, fraction == 0);
}

void ProgressDisplay::finish(std::size_t index, double seconds, const std::string& counts) {
  if (style_ == ProgressStyle::kLines) {
    std::fprintf(stderr, "%s: %s %zu/%zu %s: %.2f s%s%s\n", command_.c_str(), unit_.c_str(), index + 1, phases_.size(),
                 phases_[index].c_str(), seconds, counts.empty() ? "" : ", ", counts.c_str());
    std::fflush(stderr);
  } else if (style_ == ProgressStyle::kBar) {
    draw(index, 1, true);
  }
}

void ProgressDisplay::close() {
  if (style_ == ProgressStyle::kBar && drawn_) {
    std::fprintf(stderr, "\n");
    std::fflush(stderr);
    drawn_ = false;
  }
}

void ProgressDisplay::draw(std::size_t index, double fraction, bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double total = std::accumulate(weights_.begin(), weights_.end(), 0.0);
  const double done = std::accumulate(weights_.begin(), weights_.begin() + long(index), 0.0) +
                      weights_[index] * std::min(1.0, std::max(0.0, fraction));
  const double share = total > 0 ? done / total : 0;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  constexpr int kWidth = 30;
  const int filled = int(std::lround(share * kWidth));
  std::string bar(std::size_t(filled), '#');
  bar.append(std::size_t(kWidth - filled), '.');
  char estimate[32] = "";
  if (share >= 0.01 && share < 1) std::snprintf(estimate, sizeof estimate, ", about %.0f s left", elapsed * (1 - share) / share);
  std::fprintf(stderr, "\r%s [%s] %3.0f%% %s %zu/%zu %s, %.1f s%s\x1b[K", command_.c_str(), bar.c_str(), 100 * share,
               unit_.c_str(), index + 1, phases_.size(), phases_[index].c_str(), elapsed, estimate);
  std::fflush(stderr);
  drawn_ = true;
}

ProgressDisplay pipeline_display(ProgressStyle style, int upto) {
  static const double typical_share[] = {6, 4, 4, 7, 3, 15, 61};  // 10^5 sphere, steps 1..7
  std::vector<std::string> names;
  std::vector<double> weights;
  for (int step = 1; step <= upto; ++step) {
    names.push_back(step_name(step));
    weights.push_back(typical_share[step - 1]);
  }
  return ProgressDisplay(style, "sdg", "step", std::move(names), std::move(weights));
}

Progress pipeline_progress(ProgressDisplay& display) {
  return [&display](int step, double fraction, const StageTiming* finished) {
    const std::size_t index = std::size_t(step - 1);
    if (finished)
      display.finish(index, finished->seconds, std::to_string(finished->edges) + " edges");
    else
      display.update(index, fraction);
  };
}

}  // namespace sdg::cli
