// A stage of the reconstruction as an SVG picture in the style of the paper's
// figures (Figures 1, 4-7, 9, 14, 15, 18): the points, the edges of SDG(k)
// coloured by the step that added them (SDG(1) black, Step 2 blue, Step 5
// violet, Step 6 light green), on SDG(3) the rings orange and the paths green,
// on SDG(4) the edges Step 4 deleted dashed red, and the final mesh shaded
// with its border edges highlighted; a legend names what is drawn.
// Orthographic projection from a fixed view point (z up), painter's order.
#pragma once

#include "cli/stage_scene.hpp"

#include <string>

namespace sdg::cli {

struct View {
  double azimuth = 35;    // degrees about the z axis
  double elevation = 25;  // degrees above the xy plane
};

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

}  // namespace sdg::cli
