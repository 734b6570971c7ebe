// The mesh counts of docs/spec/mesh_counts.md against the hand-derived
// expectations of testdata/counts.json (shared with the pipeline's own
// implementation of the same definitions): every field a case gives must match.
#include "certify.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sdg::verify;
using nlohmann::json;

namespace {

const std::string kTestdata = SDG_VERIFY_TESTDATA;

// The certificate's counts in the shape of a counts.json case.
json counts_of(const Certificate& c) {
  const json t = to_json(c)["topology"];
  json per_component = json::array();
  for (const json& comp : t["per_component"])
    per_component.push_back({{"faces", comp["faces"]},
                             {"boundary_loops", comp["boundary_loops"]},
                             {"bow_tie_vertices", comp["bow_tie_vertices"]},
                             {"euler_characteristic", comp["euler_characteristic"]},
                             {"split_euler_characteristic", comp["split_euler_characteristic"]},
                             {"orientable", comp["orientable"]},
                             {"genus", comp["genus"]}});
  return {{"components", t["components"]}, {"boundary_loops", t["boundary_loops"]},
          {"bow_tie_vertices", t["bow_tie_vertices"]}, {"unused_points", t["unused_points"]},
          {"per_component", per_component}, {"loops", t["loops"]}, {"bow_ties", t["bow_ties"]}};
}

}  // namespace

TEST_CASE("mesh counts match testdata/counts.json") {
  std::ifstream in(kTestdata + "/counts.json");
  REQUIRE(in);
  const json cases = json::parse(in);
  REQUIRE(cases.size() >= 10);
  for (const json& expected : cases) {
    const std::string mesh = expected["mesh"];
    const std::optional<std::string> points =
        expected["points"].is_null() ? std::nullopt : std::optional<std::string>(kTestdata + "/" + expected["points"].get<std::string>());
    const json found = counts_of(certify_files(kTestdata + "/" + mesh, points, {}));
    for (const auto& [key, value] : expected.items()) {
      if (key == "mesh" || key == "points") continue;
      INFO(mesh << (points ? " with " + *points : "") << ": " << key);
      CHECK(found[key] == value);
    }
  }
}
