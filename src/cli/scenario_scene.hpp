// A scenario fixture (docs/spec/scenarios.md: points, the current graph and
// faces, a candidate and the expected verdict) as a picture: the given graph
// (and faces) as drawn by `sdg render`, the candidate highlighted (an edge,
// the two edges of Rule 7 and Definitions 3 and 4, a triangle p a b, a cycle or a
// path), the expected witness in the witness colour, and a step's expected
// result in that step's colours (new edges, Step 4's deletions, rings and
// paths, Step 7's triangles) with its expected refusals. The fixture is drawn
// as written; only a Step 2 or pipeline fixture without a graph gets SDG(1)
// computed.
#pragma once

#include "cli/stage_scene.hpp"
#include "cli/svg_picture.hpp"

#include <string>

namespace sdg::cli {

struct ScenarioPicture {
  StageScene scene;          // SDG(1) .. SDG(k) by kind (the given graph before the last), faces for Step 7 kinds
  PictureRequest request;    // stage, highlights, title, caption, story
};

// True for a path ending in .json whose object has "kind" and "points".
bool is_scenario_file(const std::string& path);

// Throws InputError on a malformed fixture.
ScenarioPicture scenario_picture(const std::string& path);

}  // namespace sdg::cli
