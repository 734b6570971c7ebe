// The Trace: every decision of every step, so that any result can be
// explained ("which rule rejected this edge?"). A decision names its step,
// the rule (or operation) that decided, the candidate (an edge or a face as
// canonical point indices), the verdict, and the witness that rejected it
// (a point, an edge or a face), with an optional note and named values: the
// numbers behind the verdict, as approximations for the reader (they are
// computed after the exact decision and never take part in it).
// Written as JSON Lines with input-file point indices by write_trace
// (io/trace_writer.hpp, docs/spec/trace.md).
#pragma once

#include "sdg/core/verdict.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sdg {

struct Decision {
  int step = 0;
  std::string rule;
  std::vector<std::size_t> candidate;
  bool accepted = false;
  WitnessKind witness_kind = WitnessKind::kNone;
  std::vector<std::size_t> witness;
  std::string note;
  std::vector<std::pair<std::string, double>> values;  // e.g. {"length", 0.12}; written as a JSON object
  // A Rule 14 refusal under def5_completion = admitted_triangles: the
  // triangles p x y its completions left out, as the pairs (x, y) (canonical
  // indices); written as "def5_excluded" when not empty.
  std::vector<std::pair<std::size_t, std::size_t>> def5_excluded;
  // The rule_set line only: the reading profile and every reading's value
  // (docs/spec/readings.md); written with "trace_format": 2 when set. Empty for
  // the legacy reading set, whose traces keep their first format.
  std::string profile;
  std::vector<std::pair<std::string, std::string>> readings;
};

class Trace {
 public:
  explicit Trace(bool enabled = false) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  void record(Decision d) {
    if (enabled_) decisions_.push_back(std::move(d));
  }
  const std::vector<Decision>& decisions() const { return decisions_; }

 private:
  bool enabled_;
  std::vector<Decision> decisions_;
};

}  // namespace sdg
