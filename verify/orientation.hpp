// The checker's exact orientation predicates on the mesh's vertices, for the
// face-intersection check. Each vertex is kept twice: as an interval enclosure
// of its rational coordinates (the filter) and in homogeneous integer
// coordinates (X, Y, Z, W), W > 0 the least common denominator, so that the
// exact fallback is an integer determinant with no rational normalisation:
//   orient3(p, q, r, s) = sign det[q − p, r − p, s − p] = −sign det4[(X, Y, Z, W) of p, q, r, s],
//   orient2(k; p, q, r)  = sign of the 2-D orientation after dropping axis k
//                        = sign det3[(the two kept coordinates, W) of p, q, r].
// The filter answers only when the interval excludes zero or is exactly {0}.
//
// Call with the FPU rounding upward (a CGAL::Protect_FPU_rounding<true> guard
// alive): the filter uses unprotected intervals; the integer fallback uses no
// floating point.
#pragma once

#include "exact_vector.hpp"
#include "interval_vector.hpp"

#include <gmpxx.h>

#include <array>
#include <vector>

namespace sdg::verify {

class Orientation {
 public:
  explicit Orientation(const std::vector<ExactPoint>& points);

  // sign det[q − p, r − p, s − p]: +1 when s lies on the side of the plane pqr
  // that (q − p) × (r − p) points to, 0 when coplanar.
  int orient3(std::size_t p, std::size_t q, std::size_t r, std::size_t s) const;

  // sign of the orientation of p, q, r projected along axis k (0: x, 1: y, 2: z):
  // the coordinates ((k + 1) mod 3, (k + 2) mod 3) are kept, in that order.
  int orient2(int k, std::size_t p, std::size_t q, std::size_t r) const;

  // sign(coordinate c of p − coordinate c of q), exact.
  int compare_coordinate(int c, std::size_t p, std::size_t q) const;

 private:
  const std::vector<ExactPoint>& points_;
  std::vector<std::array<UnprotectedInterval, 3>> enclosure_;
  std::vector<std::array<mpz_class, 4>> homogeneous_;
};

}  // namespace sdg::verify
