// The answer of a rule (docs/spec/rules.md): accept, or reject with the
// witness that violates the rule — an edge cd (Rule 1), a point p (Rule 2), a
// face (Rules 10, 12), the rings or objects a new edge would join (Rules 4, 8)
// — or with none when the candidate itself is what fails (Rule 13: the pair is
// too open). The trace records the witness under its kind's name.
#pragma once

#include "sdg/core/face.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sdg {

// What a witness is. In the trace (docs/spec/trace.md) each kind is written
// as its name: "point", "edge", "face", "cycle", "rings", "objects"; kNone
// writes no witness.
enum class WitnessKind { kNone, kPoint, kEdge, kFace, kCycle, kRings, kObjects };

// The trace name of a kind ("" for kNone).
const char* witness_kind_name(WitnessKind kind);

struct Verdict {
  bool accepted = true;
  WitnessKind witness_kind = WitnessKind::kNone;
  std::vector<std::size_t> witness;  // canonical point indices

  static Verdict accept() { return {}; }
  // Rejected without a witness: the candidate itself fails.
  static Verdict reject() { return {false, WitnessKind::kNone, {}}; }
  static Verdict rejected_by_edge(std::size_t c, std::size_t d) { return {false, WitnessKind::kEdge, {c, d}}; }
  static Verdict rejected_by_point(std::size_t p) { return {false, WitnessKind::kPoint, {p}}; }
  static Verdict rejected_by_face(const Face& f) { return {false, WitnessKind::kFace, {f[0], f[1], f[2]}}; }
  static Verdict rejected_by(WitnessKind kind, std::vector<std::size_t> witness) {
    return {false, kind, std::move(witness)};
  }
};

}  // namespace sdg
