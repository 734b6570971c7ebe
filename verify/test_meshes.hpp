// Test meshes for the checker's tests: OFF text for hand-made cases, and
// generators of valid closed/bounded surfaces (coordinates: the exact values of
// the doubles computed, so every test decision is still exact).
#pragma once

#include "exact_vector.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <cmath>
#include <map>
#include <string>
#include <tuple>

namespace sdg::verify::test {

inline RawMesh off(const std::string& text) { return read_off("test.off", text); }

inline Point3 exact_point(double x, double y, double z) { return {Rational(x), Rational(y), Rational(z)}; }

// Quads (a, b, c, d) split along a–c.
inline void add_quad(RawMesh& m, std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
  m.faces.push_back({a, b, c});
  m.faces.push_back({a, c, d});
}

// Torus with radii R > r, nu × nv quads split into triangles, consistently oriented.
inline RawMesh torus(std::size_t nu, std::size_t nv, double R = 3, double r = 1) {
  RawMesh m;
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.vertices.push_back(exact_point((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                       r * std::sin(v)));
    }
  auto id = [&](std::size_t i, std::size_t j) { return (i % nu) * nv + (j % nv); };
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) add_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

// Möbius strip of n quads around a circle of radius R, half width w.
inline RawMesh moebius(std::size_t n, double R = 3, double w = 1) {
  RawMesh m;
  for (std::size_t i = 0; i < n; ++i)
    for (int side : {-1, 1}) {
      const double u = 2 * M_PI * i / n, s = side * w;
      m.vertices.push_back(exact_point((R + s * std::cos(u / 2)) * std::cos(u), (R + s * std::cos(u / 2)) * std::sin(u),
                                       s * std::sin(u / 2)));
    }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    // after a full turn the strip comes back flipped: side −1 meets side +1
    const std::size_t c = i + 1 < n ? 2 * (i + 1) + 1 : 0, d = i + 1 < n ? 2 * (i + 1) : 1;
    add_quad(m, a, b, c, d);
  }
  return m;
}

// The surface of the cube [0, n]³ with every face split into n × n quads; when
// `on_sphere`, every vertex is pushed onto the unit sphere around the centre.
inline RawMesh cube_surface(std::size_t n, bool on_sphere) {
  RawMesh m;
  std::map<std::tuple<long, long, long>, std::size_t> index;
  auto vertex = [&](long x, long y, long z) {
    auto [it, fresh] = index.try_emplace({x, y, z}, m.vertices.size());
    if (fresh) {
      double px = x - n / 2.0, py = y - n / 2.0, pz = z - n / 2.0;
      if (on_sphere) {
        const double len = std::sqrt(px * px + py * py + pz * pz);
        px /= len, py /= len, pz /= len;
      }
      m.vertices.push_back(exact_point(px, py, pz));
    }
    return it->second;
  };
  const long N = static_cast<long>(n);
  for (int axis = 0; axis < 3; ++axis)
    for (long level : {0L, N}) {
      auto at = [&](long i, long j) {
        long c[3];
        c[axis] = level, c[(axis + 1) % 3] = i, c[(axis + 2) % 3] = j;
        return vertex(c[0], c[1], c[2]);
      };
      for (long i = 0; i < N; ++i)
        for (long j = 0; j < N; ++j) {
          // (axis+1, axis+2) is a right-handed frame with the outward normal at level N
          if (level == N) add_quad(m, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
          else add_quad(m, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
        }
    }
  return m;
}

// A k × k grid of unit squares in z = 0 with heights from `height(i, j)`.
template <class Height>
RawMesh grid(std::size_t k, Height height) {
  RawMesh m;
  for (std::size_t i = 0; i <= k; ++i)
    for (std::size_t j = 0; j <= k; ++j)
      m.vertices.push_back({Rational(static_cast<long>(i)), Rational(static_cast<long>(j)), height(i, j)});
  auto id = [&](std::size_t i, std::size_t j) { return i * (k + 1) + j; };
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) add_quad(m, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return m;
}

}  // namespace sdg::verify::test
