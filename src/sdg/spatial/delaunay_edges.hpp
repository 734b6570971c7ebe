// The edges of the Delaunay triangulation of the canonical points, computed by
// CGAL with exact predicates on the exact rational coordinates (Epeck: interval
// filters, GMP fallback). Works for any dimension of the point set: collinear
// and coplanar sets give the edges of the 1- or 2-dimensional triangulation.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/graph/sdg.hpp"

#include <vector>

namespace sdg {

// Every finite Delaunay edge (i < j, canonical indices), sorted.
std::vector<EdgeKey> delaunay_edges(const std::vector<Point3>& points);

}  // namespace sdg
