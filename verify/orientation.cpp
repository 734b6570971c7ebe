// See orientation.hpp: interval filter, then integer determinants.
#include "orientation.hpp"

namespace sdg::verify {
namespace {

const Rational& coordinate(const ExactPoint& p, int c) { return c == 0 ? p.x : (c == 1 ? p.y : p.z); }

template <class T>
T det2(const T& a, const T& b, const T& c, const T& d) {
  return a * d - b * c;
}

}  // namespace

Orientation::Orientation(const std::vector<ExactPoint>& points) : points_(points) {
  enclosure_.reserve(points.size());
  homogeneous_.reserve(points.size());
  for (const ExactPoint& p : points) {
    enclosure_.push_back({UnprotectedInterval(CGAL::to_interval(p.x)), UnprotectedInterval(CGAL::to_interval(p.y)),
                          UnprotectedInterval(CGAL::to_interval(p.z))});
    mpz_class w = 1;
    for (int c = 0; c < 3; ++c) mpz_lcm(w.get_mpz_t(), w.get_mpz_t(), coordinate(p, c).get_den_mpz_t());
    std::array<mpz_class, 4> h;
    for (int c = 0; c < 3; ++c) h[c] = coordinate(p, c).get_num() * (w / coordinate(p, c).get_den());
    h[3] = w;
    homogeneous_.push_back(std::move(h));
  }
}

int Orientation::orient3(std::size_t p, std::size_t q, std::size_t r, std::size_t s) const {
  {
    const auto &P = enclosure_[p], &Q = enclosure_[q], &R = enclosure_[r], &S = enclosure_[s];
    const UnprotectedInterval ax = Q[0] - P[0], ay = Q[1] - P[1], az = Q[2] - P[2];
    const UnprotectedInterval bx = R[0] - P[0], by = R[1] - P[1], bz = R[2] - P[2];
    const UnprotectedInterval cx = S[0] - P[0], cy = S[1] - P[1], cz = S[2] - P[2];
    const UnprotectedInterval d = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
    if (d.inf() == 0 && d.sup() == 0) return 0;  // no rounding happened: exactly zero
  }
  // det4 of the homogeneous rows by Laplace expansion over the columns (0, 1) and (2, 3).
  const std::array<mpz_class, 4>* row[4] = {&homogeneous_[p], &homogeneous_[q], &homogeneous_[r], &homogeneous_[s]};
  auto low = [&](int i, int j) { return det2((*row[i])[0], (*row[i])[1], (*row[j])[0], (*row[j])[1]); };
  auto high = [&](int i, int j) { return det2((*row[i])[2], (*row[i])[3], (*row[j])[2], (*row[j])[3]); };
  const mpz_class det = mpz_class(low(0, 1) * high(2, 3)) - mpz_class(low(0, 2) * high(1, 3)) +
                        mpz_class(low(0, 3) * high(1, 2)) + mpz_class(low(1, 2) * high(0, 3)) -
                        mpz_class(low(1, 3) * high(0, 2)) + mpz_class(low(2, 3) * high(0, 1));
  return -sgn(det);
}

int Orientation::orient2(int k, std::size_t p, std::size_t q, std::size_t r) const {
  const int u = (k + 1) % 3, v = (k + 2) % 3;
  {
    const auto &P = enclosure_[p], &Q = enclosure_[q], &R = enclosure_[r];
    const UnprotectedInterval d = det2(Q[u] - P[u], Q[v] - P[v], R[u] - P[u], R[v] - P[v]);
    if (d.inf() > 0) return 1;
    if (d.sup() < 0) return -1;
    if (d.inf() == 0 && d.sup() == 0) return 0;
  }
  const auto &P = homogeneous_[p], &Q = homogeneous_[q], &R = homogeneous_[r];
  // det3 [[u, v, w]] of p, q, r, expanded along the first row.
  const mpz_class det = P[u] * mpz_class(Q[v] * R[3] - Q[3] * R[v]) - P[v] * mpz_class(Q[u] * R[3] - Q[3] * R[u]) +
                        P[3] * mpz_class(Q[u] * R[v] - Q[v] * R[u]);
  return sgn(det);
}

int Orientation::compare_coordinate(int c, std::size_t p, std::size_t q) const {
  return cmp(coordinate(points_[p], c), coordinate(points_[q], c));
}

}  // namespace sdg::verify
