// Interpolation: the mesh must interpolate the input points exactly. Points
// are compared as sets of exact positions: each distinct input point must be
// the position of a vertex used by some face, and each used vertex position must
// be an input point. Unreferenced mesh vertices (sdg keeps every input point as
// a vertex, duplicates included) are counted, not reported.
#include "checks.hpp"

#include <algorithm>
#include <numeric>

namespace sdg::verify {
namespace {

// Indices of `points` in lexicographic order, one per distinct position (the smallest index).
std::vector<std::size_t> distinct_sorted(const std::vector<ExactPoint>& points, std::vector<std::size_t> indices) {
  std::stable_sort(indices.begin(), indices.end(),
                   [&](std::size_t i, std::size_t j) { return lexicographically_less(points[i], points[j]); });
  indices.erase(std::unique(indices.begin(), indices.end(),
                            [&](std::size_t i, std::size_t j) { return points[i] == points[j]; }),
                indices.end());
  return indices;
}

}  // namespace

Interpolation check_interpolation(const TriangleMesh& m, const std::vector<ExactPoint>& points,
                                  const CheckOptions& options, std::vector<Violation>& out) {
  Interpolation result;
  result.checked = true;
  result.input_points_read = points.size();
  std::vector<bool> referenced(m.vertices.size(), false);
  for (const Triangle& t : m.triangles)
    for (std::size_t v : t.v) referenced[v] = true;
  std::vector<std::size_t> used;
  for (std::size_t v = 0; v < referenced.size(); ++v) {
    if (referenced[v]) used.push_back(v);
    else ++result.unreferenced_vertices;
  }
  std::vector<std::size_t> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  const std::vector<std::size_t> input = distinct_sorted(points, std::move(all));
  const std::vector<std::size_t> vertex = distinct_sorted(m.vertices, std::move(used));
  result.input_points = input.size();

  std::vector<std::size_t> missing, extra;
  std::size_t i = 0, j = 0;
  while (i < input.size() || j < vertex.size()) {
    if (j == vertex.size() || (i < input.size() && lexicographically_less(points[input[i]], m.point(vertex[j])))) {
      missing.push_back(input[i++]);
    } else if (i == input.size() || lexicographically_less(m.point(vertex[j]), points[input[i]])) {
      extra.push_back(vertex[j++]);
    } else {
      ++result.used_points, ++i, ++j;
    }
  }
  result.extra_vertices = extra.size();
  std::sort(missing.begin(), missing.end());
  std::sort(extra.begin(), extra.end());
  Violation missing_v{"interpolation_missing_point"}, extra_v{"interpolation_extra_vertex"};
  for (std::size_t p : missing) add_witness(missing_v, {{"point", p}}, options);
  for (std::size_t v : extra) add_witness(extra_v, {{"vertex", v}}, options);
  if (missing_v.count) out.push_back(std::move(missing_v));
  if (extra_v.count) out.push_back(std::move(extra_v));
  return result;
}

}  // namespace sdg::verify
