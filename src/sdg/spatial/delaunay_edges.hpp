// The edges of the Delaunay triangulation of the canonical points, computed by
// CGAL with predicates that are exact on the exact rational coordinates.
// Works for any dimension of the point set: collinear and coplanar sets give
// the edges of the 1- or 2-dimensional triangulation.
//
// Route (docs/spec/step1.md): the Delaunay predicates are invariant under a
// uniform positive scaling, so when every coordinate times the common
// denominator D of all coordinates is an integer of magnitude < 2^53 (every
// decimal scan with a fixed number of digits), the scaled integers are exact
// doubles and CGAL's Epick kernel (exact predicates on doubles, static
// filters) decides exactly and fast. Otherwise, when every coordinate is itself
// a double (binary PLY), Epick runs on them unscaled. Otherwise Epeck (interval
// filters on the rationals, GMP fallback).
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/graph/sdg.hpp"

#include <vector>

namespace sdg {

enum class DelaunayRoute { automatic, lazy_exact };

// Every finite Delaunay edge (i < j, canonical indices), sorted. `lazy_exact`
// forces the Epeck route (used by the tests that compare the routes).
std::vector<EdgeKey> delaunay_edges(const std::vector<Point3>& points,
                                    DelaunayRoute route = DelaunayRoute::automatic);

}  // namespace sdg
