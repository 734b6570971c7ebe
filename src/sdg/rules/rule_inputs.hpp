// What a step offers the rules it takes from the registry (registry.hpp,
// RuleInfo::edge_form and triangle_form; docs/architecture.md, "How a
// candidate flows"). A rule's form is built once per step from these inputs:
// it prepares its struct from the parameters and the readings, keeps what it
// reads of the step's indices, and builds whatever index only it consults.
// A step fills the members its rules read (the comments name the steps);
// the others stay null. Every pointer, and the references, must outlive the
// rules built from them.
#pragma once

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace sdg {

struct RuleContext;
struct Verdict;
struct EdgeCandidate;
struct TriangleCandidate;
class ReadingSet;
class Sdg;
class RuleSet;
class PointKdTree;
class FeatureIndex;
class FaceBoxTree;
class TriangleIntersection;
class Rule01Index;
class TriangulationAroundPoint;

// Definition 5's triangulation around each point as Step 7 keeps it while FT
// grows (Rule 14).
class FansAroundPoints {
 public:
  // The triangulation around p, with N(p) from the current graph and the faces at p.
  virtual TriangulationAroundPoint& around(std::size_t p) = 0;
  // The same at x, N(x) completed by y while the closing edge xy is not yet in the graph.
  virtual TriangulationAroundPoint& around_with(std::size_t x, std::size_t y) = 0;
  // Reading def5_completion = admitted_triangles: does the step admit the
  // triangle of the pair (p; x, y) now, by its rules before Rule 14? Empty
  // under every_triangle.
  virtual const std::function<bool(std::size_t p, std::size_t x, std::size_t y)>& admits() const = 0;

 protected:
  ~FansAroundPoints() = default;
};

// A rule's test of one candidate, as built for a step.
using EdgeTest = std::function<Verdict(const EdgeCandidate&)>;
using TriangleTest = std::function<Verdict(const TriangleCandidate&)>;

struct StepInputs {
  int step;                                  // 2 .. 7
  const RuleContext& context;                // points, parameters, brute or indexed
  const RuleSet& rules;                      // the enabled entries, the user-defined rules
  const ReadingSet& readings;
  const Sdg& graph;                          // the graph as the step begins
  const PointKdTree* points_index = nullptr;  // the points' kd-tree; null in the brute form
  const Rule01Index* rule01_index = nullptr;  // Steps 2, 5, 6, 7: Rule 1's index, which the step tells of its edges
  const FeatureIndex* features = nullptr;     // Steps 4, 6: the rings and paths of Step 3
  // Step 6: the pairs of rings that Step 4 separated (Rule 8), sorted.
  const std::vector<std::pair<std::size_t, std::size_t>>* separated_rings = nullptr;
  // Step 7: the boxes of FT's faces (null in the brute form), the triangle
  // intersection test, and Definition 5's triangulations around the points.
  const FaceBoxTree* face_boxes = nullptr;
  const TriangleIntersection* intersection = nullptr;
  FansAroundPoints* fans = nullptr;
};

}  // namespace sdg
