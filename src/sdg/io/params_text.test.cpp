#include "sdg/io/params_text.hpp"

#include "sdg/testing/scratch_dir.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace sdg;

TEST_CASE("the parameter table names every parameter", "[params]") {
  CHECK(params_table(Params()).find("edge_overlay_anglemin") != std::string::npos);
}

TEST_CASE("set_param is exact and validates", "[params]") {
  Params p;
  set_param_assignment(p, "clustering_factormax=2.1");
  CHECK(p.clustering_factormax == Rational(21, 10));
  CHECK_THROWS_WITH(set_param(p, "nope", "1"), Catch::Contains("unknown parameter 'nope'"));
  CHECK_THROWS_WITH(set_param(p, "edgepair_anglemax", "181"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(set_param(p, "clustering_factormax", "0"), Catch::Contains("out of range"));
  CHECK_THROWS_WITH(set_param(p, "clustering_factormax", "abc"), Catch::Contains("not a finite decimal"));
  CHECK_THROWS_WITH(set_param_assignment(p, "clustering_factormax"), Catch::Contains("expected name=value"));
}

TEST_CASE("a JSON parameter file keeps the exact text of numbers", "[params]") {
  const testing::ScratchDir dir;
  const std::string path = dir.file("params.json");
  std::ofstream(path) << R"({"facepair_anglemin": 59.1, "path_conn_factormax": "1.25", "edgepair_anglemax": 180})";
  Params p;
  set_params_from_json_file(p, path);
  CHECK(p.facepair_anglemin == Rational(591, 10));
  CHECK(p.path_conn_factormax == Rational(5, 4));
  CHECK(p.edgepair_anglemax == 180);
  std::ofstream(path) << R"({"facepair_anglemin": {"x": 1}})";
  CHECK_THROWS_WITH(set_params_from_json_file(p, path), Catch::Contains("nested objects"));
  std::ofstream(path) << R"({"facepair_anglemin": 1)";
  CHECK_THROWS_AS(set_params_from_json_file(p, path), std::invalid_argument);
}
