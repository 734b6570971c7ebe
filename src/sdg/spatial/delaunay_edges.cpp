#include "sdg/spatial/delaunay_edges.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <optional>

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

// The value as a double when it is one exactly.
std::optional<double> exact_double(const Rational& q) {
  const double d = q.get_d();
  if (!std::isfinite(d) || Rational(d) != q) return std::nullopt;
  return d;
}

// Every coordinate as a double after multiplying by `scale`, if all are exact.
std::optional<std::vector<std::array<double, 3>>> exact_doubles(const std::vector<Point3>& points,
                                                               const Rational& scale) {
  std::vector<std::array<double, 3>> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Rational* c[3] = {&points[i].x, &points[i].y, &points[i].z};
    for (int k = 0; k < 3; ++k) {
      const auto d = exact_double(*c[k] * scale);
      if (!d) return std::nullopt;
      out[i][std::size_t(k)] = *d;
    }
  }
  return out;
}

// Common denominator of all coordinates, when scaling by it yields integers below 2^53.
std::optional<Rational> integer_scale(const std::vector<Point3>& points) {
  mpz_class denominator = 1;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z}) {
      mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), c->get_den_mpz_t());
      if (mpz_sizeinbase(denominator.get_mpz_t(), 2) > 64) return std::nullopt;
    }
  const mpz_class limit = mpz_class(1) << 53;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z})
      if (abs(c->get_num()) * (denominator / c->get_den()) >= limit) return std::nullopt;
  return Rational(denominator);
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
  if (route == DelaunayRoute::automatic) {
    if (const auto scale = integer_scale(points))
      if (const auto scaled = exact_doubles(points, *scale)) return double_route(*scaled);
    if (const auto unscaled = exact_doubles(points, Rational(1))) return double_route(*unscaled);
  }
  return lazy_exact_route(points);
}

}  // namespace sdg
