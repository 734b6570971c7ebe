#include "sdg/io/trace_writer.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

using namespace sdg;

TEST_CASE("the trace is written as JSON Lines with input indices", "[trace]") {
  const PointSet points = make_point_set({{5, 0, 0}, {0, 0, 0}, {1, 1, 1}}, "t");  // canonical: 1, 2, 0
  Trace trace(true);
  trace.record({1, "emst", {0, 1}, true, WitnessKind::kNone, {}, ""});
  trace.record({2, "rule02", {0, 2}, false, WitnessKind::kPoint, {1}, "angle 3 < 10"});
  write_trace("trace_test_tmp.jsonl", trace, points);
  CHECK(read_file_bytes("trace_test_tmp.jsonl") ==
        "{\"candidate\":[1,2],\"rule\":\"emst\",\"step\":1,\"verdict\":\"accepted\"}\n"
        "{\"candidate\":[1,0],\"note\":\"angle 3 < 10\",\"rule\":\"rule02\",\"step\":2,\"verdict\":\"rejected\","
        "\"witness\":[2],\"witness_kind\":\"point\"}\n");
  std::remove("trace_test_tmp.jsonl");
  Trace off;
  off.record({1, "emst", {0, 1}, true, WitnessKind::kNone, {}, ""});
  CHECK(off.decisions().empty());
}
