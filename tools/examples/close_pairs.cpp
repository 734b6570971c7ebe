// sdg-close-pairs: counts the pairs of points that force a thin triangle
// (docs/gallery.md). For mutual nearest neighbours a, b with |ab| = e and D the
// distance from a or b to the nearest third point, e < D sin(theta) means that
// any triangle a b x has an angle < theta at x (sin x <= e / |bx| <= e / D, and
// x, opposite the shortest side, is acute). A mesh that interpolates a and b
// without a triangle on ab must run a triangle edge between them, within e of
// a, which is as thin. theta = thin_triangle_anglemin (Rule 2, 10 degrees).
// A diagnostic in doubles (no decision of sdg depends on it); O(n^2).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"sdg-close-pairs: pairs of points closer than sin(theta) times their distance to any third point"};
  std::string input;
  double theta = 10;
  app.add_option("points", input, "Point file (.xyz: x y z per line)")->required();
  app.add_option("--theta", theta, "Angle in degrees (default 10, thin_triangle_anglemin)");
  CLI11_PARSE(app, argc, argv);
  std::ifstream in(input);
  if (!in) {
    std::fprintf(stderr, "sdg-close-pairs: cannot read %s\n", input.c_str());
    return 2;
  }
  std::vector<std::array<double, 3>> p;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::array<double, 3> q{};
    if (s >> q[0] >> q[1] >> q[2]) p.push_back(q);
  }
  const auto d = [&](std::size_t i, std::size_t j) {
    return std::hypot(p[i][0] - p[j][0], p[i][1] - p[j][1], p[i][2] - p[j][2]);
  };
  const std::size_t n = p.size();
  std::vector<std::size_t> nearest(n);
  std::vector<double> first(n, std::numeric_limits<double>::max()), second(n, std::numeric_limits<double>::max());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double x = d(i, j);
      if (x < first[i]) {
        second[i] = first[i];
        first[i] = x;
        nearest[i] = j;
      } else if (x < second[i]) {
        second[i] = x;
      }
    }
  const double s = std::sin(theta * 3.14159265358979323846 / 180);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = nearest[i];
    if (j < i || nearest[j] != i) continue;  // each mutual pair once
    if (first[i] < s * std::min(second[i], second[j])) ++pairs;
  }
  std::printf("%zu points, %zu pairs forcing an angle below %g degrees\n", n, pairs, theta);
  return 0;
}
