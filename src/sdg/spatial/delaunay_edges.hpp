// The edges of the Delaunay triangulation of the canonical points, computed by
// CGAL with predicates that are exact on the exact rational coordinates.
// Works for any dimension of the point set: collinear and coplanar sets give
// the edges of the 1- or 2-dimensional triangulation.
//
// Route (docs/spec/step1.md): the Delaunay predicates are invariant under a
// uniform positive scaling, so on the exact double images of the points
// (exact/exact_doubles.hpp) CGAL's Epick kernel decides exactly and fast;
// otherwise Epeck (interval filters on the rationals, GMP fallback).
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/exact/rational.hpp"

#include <vector>

namespace sdg {

enum class DelaunayRoute { automatic, lazy_exact };

// Every finite Delaunay edge (i < j, canonical indices), sorted. `lazy_exact`
// forces the Epeck route (used by the tests that compare the routes).
std::vector<EdgeKey> delaunay_edges(const std::vector<Point3>& points,
                                    DelaunayRoute route = DelaunayRoute::automatic);

}  // namespace sdg
