// A stage of the reconstruction as an SVG picture in the style of the paper's
// figures (Figures 1, 4-7, 9, 14, 15, 18): the points, the edges of SDG(k)
// coloured by the step that added them (SDG(1) black, Step 2 blue, Step 5
// violet, Step 6 light green), on SDG(3) the rings orange and the paths green,
// on SDG(4) the edges Step 4 deleted dashed red, and the final mesh shaded
// with its border edges highlighted, its bow-tie vertices ringed and the
// edges where its orientation folds marked. Orthographic projection from a
// view point about the up axis (chosen from the data unless given:
// choose_up_axis), in one painter's order (far first); when the mesh
// is known, its faces hide what lies behind them on every stage (white
// occluders), so the far side of a surface does not show through.
//
// For teaching (docs/spec/explain.md): highlighted points, edges and faces
// (a decision's candidate and witness), a zoom into the neighbourhood of a
// point, index labels and names, a "new in this step only" mode, and a
// caption that names the rules the step ran, the rule set, the readings and
// the changed parameters. The title and caption sit above the drawing, the
// legend and notes in a band below it; the drawing fills the rest.
#pragma once

#include "cli/stage_scene.hpp"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace sdg::cli {

struct View {
  double azimuth = 35;    // degrees about the up axis
  double elevation = 25;  // degrees above the plane across it
  int up = 2;             // the up axis: 0 x, 1 y, 2 z
};

// Drawn over everything: a point (1 index), an edge (2), a face (3) or a
// closed polyline (more, e.g. a ring). Dashed when the edge or face is not in
// what the picture shows (a refused candidate).
struct Highlight {
  enum class Role { kCandidate, kWitness };
  std::vector<std::size_t> ids;
  Role role = Role::kCandidate;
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
  bool occlude = true;    // the mesh's faces hide what is behind them (when the mesh is known)
  bool new_only = false;  // what this step added in colour, the rest grey; the mesh: faces from `faces_before` on
  std::size_t faces_before = 0;
  std::vector<std::size_t> around;  // zoom: the ball of `radius` about the centroid of these points
  double radius = 0;
  std::vector<Highlight> highlights;
  std::string highlight_label;  // legend text of the highlights (e.g. "candidate (refused)")
  std::string witness_label;
  bool labels = false;                        // every drawn point with its index
  std::map<std::size_t, std::string> names;   // points named as in the paper's figures ("a", "b", ...)
  std::string title, caption;                 // override the stage's
  std::vector<std::string> story;             // sentences under the caption (a decision, the paper's words)
  std::vector<std::string> notes;             // lines in the band below: rule set, readings, parameters
  std::vector<std::string> disabled;          // rules and definitions the run disabled (for the caption)
  bool slide = false;                         // larger type for projection
};

std::string stage_picture_svg(const StageScene& scene, const PictureRequest& request);

// The median length of SDG(1)'s edges (else of the mesh's edges): the
// sampling's scale, for the depth bias of lines over faces and zoom radii.
double typical_length(const StageScene& scene);

// Colours of the legend (shared with the viewer): step 1..7, ring, path, deleted, border.
std::string step_colour(int step);
extern const char* const kRingColour;
extern const char* const kPathColour;
extern const char* const kDeletedColour;
extern const char* const kBorderColour;
extern const char* const kCandidateColour;
extern const char* const kWitnessColour;
extern const char* const kBowtieColour;
extern const char* const kFoldColour;

}  // namespace sdg::cli
