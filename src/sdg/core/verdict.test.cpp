#include "sdg/core/verdict.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace sdg;

TEST_CASE("witness kinds keep their trace names", "[verdict]") {
  CHECK(std::string(witness_kind_name(WitnessKind::kNone)).empty());
  CHECK(std::string(witness_kind_name(WitnessKind::kPoint)) == "point");
  CHECK(std::string(witness_kind_name(WitnessKind::kEdge)) == "edge");
  CHECK(std::string(witness_kind_name(WitnessKind::kFace)) == "face");
  CHECK(std::string(witness_kind_name(WitnessKind::kCycle)) == "cycle");
  CHECK(std::string(witness_kind_name(WitnessKind::kRings)) == "rings");
  CHECK(std::string(witness_kind_name(WitnessKind::kObjects)) == "objects");
  const Verdict face = Verdict::rejected_by_face({4, 7, 9});
  CHECK(!face.accepted);
  CHECK(face.witness_kind == WitnessKind::kFace);
  CHECK(face.witness == std::vector<std::size_t>{4, 7, 9});
  CHECK(Verdict::reject().witness_kind == WitnessKind::kNone);
  CHECK(Verdict::accept().accepted);
}
