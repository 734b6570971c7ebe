// What a long command shows on stderr while it runs.
//
// On a terminal: one redrawn line, a bar over the whole run with the current
// step's name and an estimate of the time left (each step weighted by its
// typical share of the run, measured on a 10^5-point sphere: docs/performance.md).
// Elsewhere (a log file, a pipe): one plain line per finished step — name,
// seconds, the counts it produced — flushed at once, so a log shows each step
// as it happens. Quiet: nothing.
#pragma once

#include "sdg/pipeline.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace sdg::cli {

enum class ProgressStyle { kBar, kLines, kQuiet };

// kBar when stderr is a terminal, kLines otherwise; kQuiet when `quiet`.
ProgressStyle progress_style_for_stderr(bool quiet);

// The paper's name of step 1..7 ("EMST", "leaf extension", ...).
const char* step_name(int step);

// A display of named phases with weights (their expected shares of the run).
class ProgressDisplay {
 public:
  // Lines read "COMMAND: UNIT k/n PHASE: ...", e.g. "sdg: step 2/7 leaf extension: 0.04 s, 5400 edges".
  ProgressDisplay(ProgressStyle style, std::string command, std::string unit, std::vector<std::string> phases,
                  std::vector<double> weights);
  // Phase `index` is `fraction` done (0 at its start).
  void update(std::size_t index, double fraction);
  // Phase `index` has finished; `counts` (e.g. "1234 edges") ends its line.
  void finish(std::size_t index, double seconds, const std::string& counts);
  // Ends the bar's line (nothing for the other styles); call before printing after the display.
  void close();

 private:
  void draw(std::size_t index, double fraction, bool force);
  ProgressStyle style_;
  std::string command_, unit_;
  std::vector<std::string> phases_;
  std::vector<double> weights_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

// The pipeline's Progress callback feeding a display of the steps 1..upto.
Progress pipeline_progress(ProgressDisplay& display);
ProgressDisplay pipeline_display(ProgressStyle style, int upto);

}  // namespace sdg::cli
