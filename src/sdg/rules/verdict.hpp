// The answer of a rule (DESIGN §7): accept, or the witness that violates it —
// the edge cd (Rule 1) or the point p (Rule 2) — so that a Trace can tell why.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace sdg {

struct Verdict {
  bool accepted = true;
  std::string witness_kind;           // "", "edge" or "point"
  std::vector<std::size_t> witness;   // canonical point indices

  static Verdict accept() { return {}; }
  static Verdict rejected_by_edge(std::size_t c, std::size_t d) { return {false, "edge", {c, d}}; }
  static Verdict rejected_by_point(std::size_t p) { return {false, "point", {p}}; }
};

}  // namespace sdg
