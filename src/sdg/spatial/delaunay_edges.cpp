#include "sdg/spatial/delaunay_edges.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>

namespace sdg {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, Kernel>;
using Tds = CGAL::Triangulation_data_structure_3<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel, Tds>;

Kernel::FT to_kernel(const Rational& q) { return Kernel::FT(Kernel::FT::ET(q.get_mpq_t())); }

}  // namespace

std::vector<EdgeKey> delaunay_edges(const std::vector<Point3>& points) {
  std::vector<std::pair<Kernel::Point_3, std::size_t>> input;
  input.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    input.emplace_back(Kernel::Point_3(to_kernel(points[i].x), to_kernel(points[i].y), to_kernel(points[i].z)), i);
  const Delaunay dt(input.begin(), input.end());
  std::vector<EdgeKey> edges;
  edges.reserve(dt.number_of_finite_edges());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const auto a = e->first->vertex(e->second)->info();
    const auto b = e->first->vertex(e->third)->info();
    edges.push_back(edge_key(a, b));
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

}  // namespace sdg
