// A scenario fixture (fixtures/README.md: points, the current graph, a
// candidate and the expected verdict) as a picture: the graph as drawn by
// `sdg render`, the candidate highlighted (dashed when it is expected to be
// rejected), the expected witness in the witness colour, the expected Step 2
// edges in Step 2's colour and the expected rings and paths in theirs. The
// fixture is drawn as written; nothing is evaluated here.
#pragma once

#include "cli/stage_scene.hpp"
#include "cli/svg_picture.hpp"

#include <string>

namespace sdg::cli {

struct ScenarioPicture {
  StageScene scene;          // one stage (SDG(1), SDG(2) or SDG(3) by kind)
  PictureRequest request;    // stage, highlights, title, caption, story
};

// True for a path ending in .json whose object has "kind" and "points".
bool is_scenario_file(const std::string& path);

// Throws InputError on a malformed fixture.
ScenarioPicture scenario_picture(const std::string& path);

}  // namespace sdg::cli
