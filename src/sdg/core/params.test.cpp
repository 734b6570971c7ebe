#include "sdg/core/params.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("parameters carry the paper's names and defaults", "[params]") {
  const Params p;
  CHECK(p.edge_overlay_anglemin == 25);
  CHECK(p.thin_triangle_anglemin == 10);
  CHECK(p.ring_classifier_anglemin == 135);
  CHECK(p.path_classifier_anglemin == 170);
  CHECK(p.almost_perpendicular_classifier_anglemin == 60);
  CHECK(p.almost_parallel_classifier_anglemax == 30);
  CHECK(p.search_space_anglemin == 45);
  CHECK(p.overlay_anglemin == 45);
  CHECK(p.facepair_anglemin == 60);
  CHECK(p.edgepair_anglemax == 120);
  CHECK(param_descriptors().size() == 16);
}
