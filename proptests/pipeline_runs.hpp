// The whole pipeline (Steps 1-7) as seen from the input: every stage as a map
// from edge (input indices) to what the SDG records about it (the step that
// added it, Step 3's feature classes), and the mesh as faces of input indices,
// so that runs on relabelled or transformed inputs compare directly.
#pragma once

#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/testing/unsorted_point_set.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <vector>

namespace sdg::proptest {

struct EdgeRecord {
  int step;
  unsigned features;
  bool operator==(const EdgeRecord& o) const { return step == o.step && features == o.features; }
};

using Stage = std::map<EdgeKey, EdgeRecord>;
using FaceKey = std::array<std::size_t, 3>;  // sorted input indices

struct Run {
  std::vector<Stage> stages;          // stages[k-1] = SDG(k), k = 1..7
  std::vector<FaceKey> faces;         // Step 7's faces in its order, corners sorted
  std::set<FaceKey> face_set() const { return {faces.begin(), faces.end()}; }
};

// The pipeline on `set`, every index translated to the input index.
// readings: the reading set (docs/spec/readings.md; default: the paper profile).
inline Run run_on(const PointSet& set, bool brute = false, const Params& params = {},
                  const ReadingSet& readings = {}) {
  Trace trace;
  const PipelineResult result = run_pipeline({set, params, brute, {}, 1, readings}, kFinalStage, trace);
  Run run;
  for (const Sdg& g : result.stages) {
    Stage stage;
    for (const auto& [a, b] : g.edges())
      stage[edge_key(set.input_index[a], set.input_index[b])] = {g.info(a, b).step, g.info(a, b).features};
    run.stages.push_back(std::move(stage));
  }
  for (const Face& f : result.faces) {
    FaceKey k{set.input_index[f[0]], set.input_index[f[1]], set.input_index[f[2]]};
    std::sort(k.begin(), k.end());
    run.faces.push_back(k);
  }
  return run;
}

// The pipeline as sdg runs it: on the points in canonical (sorted) order.
inline Run run_by_input_index(const std::vector<Point3>& points, bool brute = false, const Params& params = {},
                              const ReadingSet& readings = {}) {
  return run_on(make_point_set(points, "property"), brute, params, readings);
}

// The pipeline on the points in their given order (pairwise distinct), so
// that every step sees other indices than in run_by_input_index.
inline Run run_unsorted(const std::vector<Point3>& points, bool brute = false, const Params& params = {}) {
  return run_on(testing::unsorted_point_set(points), brute, params);
}

// A stage with every input index i replaced by label[i].
inline Stage relabelled(const Stage& stage, const std::vector<std::size_t>& label) {
  Stage out;
  for (const auto& [e, r] : stage) out[edge_key(label[e.first], label[e.second])] = r;
  return out;
}

inline std::set<FaceKey> relabelled(const std::set<FaceKey>& faces, const std::vector<std::size_t>& label) {
  std::set<FaceKey> out;
  for (FaceKey f : faces) {
    for (std::size_t& v : f) v = label[v];
    std::sort(f.begin(), f.end());
    out.insert(f);
  }
  return out;
}

inline std::vector<Point3> distinct_points(std::vector<Point3> points) {
  std::sort(points.begin(), points.end(), lexicographically_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace sdg::proptest
