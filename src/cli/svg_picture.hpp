// A stage of the reconstruction as an SVG picture in the style of the paper's
// figures (Figures 1, 4-7, 9, 14, 15, 18): the points, the edges of SDG(k)
// coloured by the step that added them (SDG(1) black, Step 2 blue, Step 5
// violet, Step 6 light green), on SDG(3) the rings orange and the paths green,
// on SDG(4) the edges Step 4 deleted dashed red, and the final mesh shaded
// with its border edges highlighted; a legend names what is drawn.
// Orthographic projection from a view point about the up axis (chosen from the
// data unless given: choose_up_axis), painter's order. The mesh marks its
// bow-tie vertices and the edges where its orientation folds.
#pragma once

#include "cli/stage_scene.hpp"

#include <string>

namespace sdg::cli {

struct View {
  double azimuth = 35;    // degrees about the up axis
  double elevation = 25;  // degrees above the plane across it
  int up = 2;             // the up axis: 0 x, 1 y, 2 z
};

// The up axis of a point set from its bounding box: for flat data (the
// smallest extent below half the middle one, e.g. terrain) the flat axis;
// otherwise the longest axis when it is 1.2 times the z extent or more (a
// y-up scan standing upright), else z.
int choose_up_axis(const std::vector<std::array<double, 3>>& points);

// What a picture shows: 0 the point set, 1..6 SDG(k), 7 the mesh (with
// `faces` faces in insertion order; all when faces exceeds the count).
struct PictureRequest {
  int stage = 0;
  std::size_t faces = std::size_t(-1);
  View view;
  int width = 960, height = 640;
};

std::string stage_picture_svg(const StageScene& scene, const PictureRequest& request);

// "SDG(3)" .. ; "points", "mesh".
std::string stage_title(int stage);
std::string stage_caption(int stage);

// Colours of the legend (shared with the viewer): step 1..7, ring, path, deleted, border.
std::string step_colour(int step);
extern const char* const kRingColour;
extern const char* const kPathColour;
extern const char* const kDeletedColour;
extern const char* const kBorderColour;
extern const char* const kBowtieColour;
extern const char* const kFoldColour;

}  // namespace sdg::cli
