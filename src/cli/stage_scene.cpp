#include "cli/stage_scene.hpp"

#include "cli/graph_edges.hpp"

#include "sdg/graph/face_orientation.hpp"
#include "sdg/graph/partition.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace sdg::cli {
namespace {

std::vector<std::array<double, 3>> to_doubles(const std::vector<Point3>& points) {
  std::vector<std::array<double, 3>> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back({p.x.get_d(), p.y.get_d(), p.z.get_d()});
  return out;
}

bool less_edge(const SceneEdge& x, const SceneEdge& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); }

}  // namespace

StageScene scene_from_pipeline(const PointSet& points, const PipelineResult& result) {
  StageScene scene;
  std::vector<Point3> input(points.input_size());
  for (std::size_t i = 0; i < points.input_size(); ++i) input[i] = points.points[points.canonical_of_input[i]];
  scene.points = to_doubles(input);
  for (const Sdg& graph : result.stages) {
    std::vector<SceneEdge> edges;
    for (const auto& [a, b] : graph.edges()) {
      const EdgeInfo& info = graph.info(a, b);
      const EdgeKey e = edge_key(points.input_index[a], points.input_index[b]);
      edges.push_back({e.first, e.second, info.step, info.features});
    }
    std::sort(edges.begin(), edges.end(), less_edge);
    scene.stages.push_back(std::move(edges));
  }
  scene.has_mesh = result.stages.size() == std::size_t(kFinalStage);
  if (scene.has_mesh) scene.stages.pop_back();  // the graph after Step 7 is SDG(6) plus closing edges
  for (const Face& f : result.faces)
    scene.faces.push_back({points.input_index[f[0]], points.input_index[f[1]], points.input_index[f[2]]});
  return scene;
}

StageScene scene_from_stages_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string first = dir + "/sdg1.obj";
  if (!fs::exists(first)) throw InputError(dir + ": no sdg1.obj (write stages with sdg reconstruct --stages-dir)");
  StageScene scene;
  scene.points = to_doubles(read_mesh_file(first).vertices);
  const std::size_t n = scene.points.size();
  std::vector<std::map<std::array<std::size_t, 2>, int>> step_of;  // per stage: edge -> step
  for (int k = 1; k <= 6 && fs::exists(dir + "/sdg" + std::to_string(k) + ".obj"); ++k) {
    std::vector<SceneEdge> edges;
    std::map<std::array<std::size_t, 2>, int> steps;
    for (const auto& [group, e] : read_graph_lines(dir + "/sdg" + std::to_string(k) + ".obj", n)) {
      SceneEdge edge{e[0], e[1], 0, 0};
      if (group.rfind("step", 0) == 0) {
        edge.step = std::stoi(group.substr(4));
      } else {
        if (group == "ring" || group == "ring_path") edge.features |= kRing;
        if (group == "path" || group == "ring_path") edge.features |= kPath;
        edge.step = k;  // walk back through the stages that contain it
        for (int j = k - 1; j >= 1; --j) {
          const auto it = step_of[j - 1].find(e);
          if (it == step_of[j - 1].end()) break;
          edge.step = it->second;
        }
      }
      steps[e] = edge.step;
      edges.push_back(edge);
    }
    std::sort(edges.begin(), edges.end(), less_edge);
    scene.stages.push_back(std::move(edges));
    step_of.push_back(std::move(steps));
  }
  const std::string mesh = dir + "/mesh.obj";
  if (fs::exists(mesh)) {
    scene.has_mesh = true;
    for (const auto& f : read_mesh_file(mesh).faces) {
      if (f.size() != 3) throw InputError(mesh + ": a face that is not a triangle");
      scene.faces.push_back({f[0], f[1], f[2]});
    }
  }
  return scene;
}

std::vector<SceneEdge> deleted_edges(const StageScene& scene, int k) {
  std::vector<SceneEdge> out;
  if (k < 2 || k > int(scene.stages.size())) return out;
  const auto& before = scene.stages[k - 2];
  const auto& now = scene.stages[k - 1];
  std::set_difference(before.begin(), before.end(), now.begin(), now.end(), std::back_inserter(out), less_edge);
  return out;
}

std::vector<std::array<std::size_t, 2>> border_edges(const std::vector<std::array<std::size_t, 3>>& faces,
                                                     bool non_manifold) {
  std::map<std::array<std::size_t, 2>, int> count;
  for (const auto& f : faces)
    for (int i = 0; i < 3; ++i) {
      const std::size_t a = f[i], b = f[(i + 1) % 3];
      ++count[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::array<std::size_t, 2>> out;
  for (const auto& [e, c] : count)
    if (non_manifold ? c > 2 : c == 1) out.push_back(e);
  return out;
}

using Corners = std::vector<std::array<std::size_t, 3>>;

std::vector<std::size_t> bowtie_vertices(const Corners& faces) {
  // Corner 3f+i; corners of one vertex joined across each edge through it.
  Partition fans_of_corners(3 * faces.size());
  auto corner = [&](std::size_t f, std::size_t v) {
    for (std::size_t i = 0; i < 3; ++i)
      if (faces[f][i] == v) return 3 * f + i;
    return 3 * f;
  };
  for (const auto& [e, ids] : faces_at_edges(faces))
    for (std::size_t k = 1; k < ids.size(); ++k)
      for (std::size_t v : {e.first, e.second}) fans_of_corners.unite(corner(ids[k], v), corner(ids[0], v));
  std::map<std::size_t, std::set<std::size_t>> fans;
  for (std::size_t c = 0; c < 3 * faces.size(); ++c) fans[faces[c / 3][c % 3]].insert(fans_of_corners.find(c));
  std::vector<std::size_t> out;
  for (const auto& [v, roots] : fans)
    if (roots.size() > 1) out.push_back(v);
  return out;
}

std::vector<std::array<std::size_t, 2>> fold_edges(const Corners& faces) {
  std::vector<std::array<std::size_t, 2>> out;
  for (const EdgeKey& e : orient_faces(faces, faces_at_edges(faces)).folds) out.push_back({e.first, e.second});
  return out;
}

}  // namespace sdg::cli
