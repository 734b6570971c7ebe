#include "sdg/spatial/delaunay_edges.hpp"

#include "sdg/exact/exact_doubles.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>

namespace sdg {
namespace {

template <typename Kernel>
std::vector<EdgeKey> edges_of_triangulation(std::vector<std::pair<typename Kernel::Point_3, std::size_t>> input) {
  using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
  using Tds = CGAL::Triangulation_data_structure_3<VertexBase>;
  using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;
  const Delaunay dt(input.begin(), input.end());
  std::vector<EdgeKey> edges;
  edges.reserve(dt.number_of_finite_edges());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e)
    edges.push_back(edge_key(e->first->vertex(e->second)->info(), e->first->vertex(e->third)->info()));
  std::sort(edges.begin(), edges.end());
  return edges;
}

std::vector<EdgeKey> lazy_exact_route(const std::vector<Point3>& points) {
  using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  auto ft = [](const Rational& q) { return Kernel::FT(Kernel::FT::ET(q.get_mpq_t())); };
  std::vector<std::pair<Kernel::Point_3, std::size_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Kernel::Point_3(ft(points[i].x), ft(points[i].y), ft(points[i].z)), i);
  return edges_of_triangulation<Kernel>(std::move(input));
}

std::vector<EdgeKey> double_route(const std::vector<std::array<double, 3>>& coordinates) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<std::pair<Kernel::Point_3, std::size_t>> input;
  input.reserve(coordinates.size());
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    input.emplace_back(Kernel::Point_3(coordinates[i][0], coordinates[i][1], coordinates[i][2]), i);
  return edges_of_triangulation<Kernel>(std::move(input));
}

}  // namespace

std::vector<EdgeKey> delaunay_edges(const std::vector<Point3>& points, DelaunayRoute route) {
  if (route == DelaunayRoute::automatic)
    if (const auto images = exact_double_images(points)) return double_route(*images);
  return lazy_exact_route(points);
}

}  // namespace sdg
