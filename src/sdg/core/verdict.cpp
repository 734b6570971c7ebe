#include "sdg/core/verdict.hpp"

namespace sdg {

const char* witness_kind_name(WitnessKind kind) {
  switch (kind) {
    case WitnessKind::kNone: return "";
    case WitnessKind::kPoint: return "point";
    case WitnessKind::kEdge: return "edge";
    case WitnessKind::kFace: return "face";
    case WitnessKind::kCycle: return "cycle";
    case WitnessKind::kRings: return "rings";
    case WitnessKind::kObjects: return "objects";
  }
  return "";
}

}  // namespace sdg
