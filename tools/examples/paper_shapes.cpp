// Point sets of the paper's example kinds (Section 6 and Fig. 11): a cube with
// sharp edges, a plane with a hole, two linked tori, a cup (open cylinder with
// a bottom), a spiral tube wound around a torus, a head-like closed surface of
// strongly varying density (ratio 10) and a mask-like open surface with one
// border. Evenly spaced forms are grids or staggered rows; random forms are
// area-uniform (the head: density-weighted) from the seeded Sampler.
#include "paper_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace sdg_examples {
namespace {

std::size_t root(double x) { return std::max<std::size_t>(3, std::size_t(std::lround(std::sqrt(std::max(x, 0.0))))); }

// ---- cube [-1,1]^3: each face an m x m grid, its sharp edges sampled twice as
// densely (spacing 1/m). With the same spacing along and across an edge, a
// point of the next face projects onto a corner of a face triangle at exactly
// 45 degrees, Rule 11's bound, which it must exceed (docs/gallery.md).
std::vector<P> even_cube(std::size_t n) {
  const std::size_t m = root(double(n) / 6), e = 2 * m;
  std::vector<P> out;
  for (std::size_t i = 0; i <= e; ++i)
    for (std::size_t j = 0; j <= e; ++j)
      for (std::size_t k = 0; k <= e; ++k) {
        const int extreme = (i == 0 || i == e) + (j == 0 || j == e) + (k == 0 || k == e);
        if (extreme == 0 || (extreme == 1 && (i % 2 || j % 2 || k % 2))) continue;
        out.push_back({-1 + double(i) / double(m), -1 + double(j) / double(m), -1 + double(k) / double(m)});
      }
  return out;
}
P random_cube(Sampler& s) {
  const int face = int(s.uniform() * 6);
  const double a = s.uniform(-1, 1), b = s.uniform(-1, 1), c = face % 2 ? 1 : -1;
  if (face < 2) return {c, a, b};
  if (face < 4) return {a, c, b};
  return {a, b, c};
}

// ---- a staggered (near-hexagonal) grid of spacing h over the square
// [-1,1]^2, kept where inside(x, y); and n_ring points on a circle.
std::vector<P> hex_grid(double h, const std::function<bool(double, double)>& inside) {
  std::vector<P> out;
  const auto rows = std::size_t(std::lround(2 / (h * std::sqrt(3.0) / 2)));
  for (std::size_t r = 0; r <= rows; ++r) {
    const double y = -1 + 2 * double(r) / double(rows);
    for (double x = -1 + ((r % 2) ? h / 2 : 0); x <= 1 + 1e-12; x += h)
      if (inside(x, y)) out.push_back({x, y, 0});
  }
  return out;
}
void add_circle(std::vector<P>& out, double radius, double h) {
  const auto m = std::size_t(std::lround(2 * kPi * radius / h));
  for (std::size_t i = 0; i < m; ++i)
    out.push_back({radius * std::cos(2 * kPi * double(i) / double(m)), radius * std::sin(2 * kPi * double(i) / double(m)), 0});
}
double hex_spacing(double area, std::size_t n) { return std::sqrt(2 * area / (std::sqrt(3.0) * double(n))); }

// ---- plane [-1,1]^2 with a circular hole of radius 0.4 (Fig. 11): the grid
// outside the hole, the hole's border sampled as a circle.
constexpr double kHole = 0.4;
std::vector<P> even_plane_hole(std::size_t n) {
  const double h = hex_spacing(4 - kPi * kHole * kHole, n);
  std::vector<P> out = hex_grid(h, [h](double x, double y) { return std::hypot(x, y) >= kHole + h / 2; });
  add_circle(out, kHole, h);
  return out;
}
P random_plane_hole(Sampler& s) {
  for (;;) {
    const double x = s.uniform(-1, 1), y = s.uniform(-1, 1);
    if (x * x + y * y >= kHole * kHole) return {x, y, 0};
  }
}

// ---- tori: centre circle radius R around axis z through the origin, tube radius r.
struct Torus { double R, r; };
P on_torus(const Torus& t, double u, double v) {
  const double w = t.R + t.r * std::cos(v);
  return {w * std::cos(u), w * std::sin(u), t.r * std::sin(v)};
}
std::vector<P> even_torus(const Torus& t, std::size_t n) {  // nv per tube circle, rows staggered
  const auto nv = 2 * std::max<std::size_t>(3, std::size_t(std::lround(std::sqrt(double(n) * t.r / t.R) / 2)));  // even: the stagger closes
  const std::size_t nu = std::max<std::size_t>(3, n / nv);
  std::vector<P> out;
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j)
      out.push_back(on_torus(t, 2 * kPi * (double(i) + 0.5 * double(j % 2)) / double(nu), 2 * kPi * double(j) / double(nv)));
  return out;
}
P random_torus(const Torus& t, Sampler& s) {
  for (;;) {
    const double u = s.uniform(0, 2 * kPi), v = s.uniform(0, 2 * kPi);
    if (s.uniform() * (t.R + t.r) > t.R + t.r * std::cos(v)) continue;
    return on_torus(t, u, v);
  }
}

// ---- two linked tori (a chain of two links): A in the xy-plane about the
// origin, B in the xz-plane about (1, 0, 0); the tubes keep 1 - 2r apart.
constexpr Torus kLink{1, 0.3};
P link_b(P p) { return {p.x + 1, p.z, p.y}; }
std::vector<P> even_linked_tori(std::size_t n) {
  std::vector<P> out = even_torus(kLink, n / 2);
  for (const P& p : even_torus(kLink, n / 2)) out.push_back(link_b(p));
  return out;
}
P random_linked_tori(Sampler& s) {
  const P p = random_torus(kLink, s);
  return s.uniform() < 0.5 ? p : link_b(p);
}

// ---- cup: open cylinder (radius 1, z in [0, 2]) with a flat bottom; the rim
// at z = 2 is its one border, the bottom circle a sharp edge.
constexpr double kCupSide = 4 * kPi, kCupBottom = kPi;
std::vector<P> even_cup(std::size_t n) {
  const double h = hex_spacing(kCupSide + kCupBottom, n), row = h * std::sqrt(3.0) / 2;
  const auto m = std::size_t(std::lround(2 * kPi / h)), rows = std::size_t(std::lround(2 / row));
  std::vector<P> out;
  for (std::size_t r = 0; r <= rows; ++r)
    for (std::size_t i = 0; i < m; ++i) {
      const double t = 2 * kPi * (double(i) + 0.5 * double(r % 2)) / double(m);
      out.push_back({std::cos(t), std::sin(t), 2 * double(r) / double(rows)});
    }
  const auto rings = std::size_t(std::lround(1 / row));
  for (std::size_t k = 1; k < rings; ++k) {  // bottom: concentric rings inside the circle z = 0
    const double rho = 1 - double(k) / double(rings);
    const auto mk = std::max<std::size_t>(5, std::size_t(std::lround(2 * kPi * rho / h)));
    for (std::size_t i = 0; i < mk; ++i) {
      const double t = 2 * kPi * (double(i) + 0.5 * double(k % 2)) / double(mk);
      out.push_back({rho * std::cos(t), rho * std::sin(t), 0});
    }
  }
  out.push_back({0, 0, 0});
  return out;
}
P random_cup(Sampler& s) {
  if (s.uniform() * (kCupSide + kCupBottom) < kCupSide) {
    const double t = s.uniform(0, 2 * kPi);
    return {std::cos(t), std::sin(t), s.uniform(0, 2)};
  }
  const double rho = std::sqrt(s.uniform()), t = s.uniform(0, 2 * kPi);
  return {rho * std::cos(t), rho * std::sin(t), 0};
}

// ---- spiral tube wound around an inner torus (Figs. 6, 15): the inner torus
// R = 1, r = 0.2; the tube (radius 0.15) follows the curve that winds 3 times
// around the torus core at distance 0.75, so the tube keeps 0.4 from the torus.
// Its 3 passes cross the torus hole at radius 0.25 from the z-axis, where they
// come within 0.25·√3 − 2·0.15 ≈ 0.13 of each other (docs/gallery.md).
constexpr Torus kInner{1, 0.2};
constexpr double kSpiralA = 0.75, kTube = 0.15;
constexpr int kWindings = 3;
P spiral_core(double t) {
  const double w = 1 + kSpiralA * std::cos(kWindings * t);
  return {w * std::cos(t), w * std::sin(t), kSpiralA * std::sin(kWindings * t)};
}
P spiral_tube_point(double t, double s) {  // frame: tangent, and the direction to the torus core made orthogonal
  const P c = spiral_core(t), a = spiral_core(t - 1e-6), b = spiral_core(t + 1e-6);
  P T{b.x - a.x, b.y - a.y, b.z - a.z};
  const double lt = std::sqrt(T.x * T.x + T.y * T.y + T.z * T.z);
  T = {T.x / lt, T.y / lt, T.z / lt};
  P N{std::cos(t) - c.x, std::sin(t) - c.y, -c.z};
  const double d = N.x * T.x + N.y * T.y + N.z * T.z;
  N = {N.x - d * T.x, N.y - d * T.y, N.z - d * T.z};
  const double ln = std::sqrt(N.x * N.x + N.y * N.y + N.z * N.z);
  N = {N.x / ln, N.y / ln, N.z / ln};
  const P B{T.y * N.z - T.z * N.y, T.z * N.x - T.x * N.z, T.x * N.y - T.y * N.x};
  const double cs = kTube * std::cos(s), sn = kTube * std::sin(s);
  return {c.x + cs * N.x + sn * B.x, c.y + cs * N.y + sn * B.y, c.z + cs * N.z + sn * B.z};
}
double spiral_length() {
  double length = 0;
  for (int i = 0; i < 4000; ++i) {
    const P a = spiral_core(2 * kPi * i / 4000), b = spiral_core(2 * kPi * (i + 1) / 4000);
    length += std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
  }
  return length;
}
double torus_area(const Torus& t) { return 4 * kPi * kPi * t.R * t.r; }
std::vector<P> even_spiral_tube(std::size_t n) {
  const double tube_area = 2 * kPi * kTube * spiral_length(), total = tube_area + torus_area(kInner);
  std::vector<P> out = even_torus(kInner, std::size_t(double(n) * torus_area(kInner) / total));
  const double h = hex_spacing(total, n);
  const auto around = std::size_t(std::lround(2 * kPi * kTube / h));
  const auto along = std::size_t(std::lround(double(n) * tube_area / total / double(around)));
  for (std::size_t i = 0; i < along; ++i)
    for (std::size_t j = 0; j < around; ++j)
      out.push_back(spiral_tube_point(2 * kPi * (double(i) + 0.5 * double(j % 2)) / double(along),
                                      2 * kPi * double(j) / double(around)));
  return out;
}
P random_spiral_tube(Sampler& s) {
  const double tube_area = 2 * kPi * kTube * spiral_length();
  if (s.uniform() * (tube_area + torus_area(kInner)) >= tube_area) return random_torus(kInner, s);
  return spiral_tube_point(s.uniform(0, 2 * kPi), s.uniform(0, 2 * kPi));  // the core's speed varies by < 25 %
}

// ---- head: a closed, star-shaped surface (an ellipsoid with a nose) whose
// density falls from the face (x = +1) to the back of the head by a factor of
// 10: the sphere's x is g(u) for u uniform, g' growing by 10 from face to back.
constexpr double kDensityRatio = 10;
double head_axis(double u) {  // u in [-1, 1] -> x in [-1, 1], dense at x = +1
  const double c = std::log(kDensityRatio) / 2;
  return 1 - 2 * (std::exp(c * (1 - u)) - 1) / (kDensityRatio - 1);
}
P head_point(double x, double t) {
  const double r = std::sqrt(std::max(0.0, 1 - x * x)), y = r * std::cos(t), z = r * std::sin(t);
  const double nose = x > 0 ? 1 + 0.25 * x * std::exp(-(y * y + (z + 0.1) * (z + 0.1)) / 0.03) : 1;
  return {0.9 * x * nose, 0.8 * y, 1.1 * z};
}
std::vector<P> even_head(std::size_t n) {
  const double golden = kPi * (3 - std::sqrt(5.0));
  std::vector<P> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(head_point(head_axis(1 - 2 * (double(i) + 0.5) / double(n)), golden * double(i)));
  return out;
}
P random_head(Sampler& s) {
  const double u = s.uniform(-1, 1);
  return head_point(head_axis(u), s.uniform(0, 2 * kPi));
}

// ---- mask: the front of a face as a height field over the unit disk (nose,
// eye sockets, cheeks); the circle of radius 1 is its one border.
P mask_point(double x, double y) {
  const auto bump = [](double x0, double y0, double w, double dx, double dy) {
    return std::exp(-((dx - x0) * (dx - x0) + (dy - y0) * (dy - y0)) / w);
  };
  const double z = 0.35 * (1 - 0.6 * (x * x + y * y)) + 0.22 * bump(0, -0.05, 0.02, x, y) -
                   0.07 * bump(-0.35, 0.3, 0.02, x, y) - 0.07 * bump(0.35, 0.3, 0.02, x, y) +
                   0.04 * bump(-0.4, -0.25, 0.05, x, y) + 0.04 * bump(0.4, -0.25, 0.05, x, y);
  return {x, y, z};
}
std::vector<P> even_mask(std::size_t n) {
  const double h = hex_spacing(kPi, n);
  std::vector<P> out = hex_grid(h, [h](double x, double y) { return std::hypot(x, y) <= 1 - h / 2; });
  add_circle(out, 1, h);
  for (P& p : out) p = mask_point(p.x, p.y);
  return out;
}
P random_mask(Sampler& s) {
  const double rho = std::sqrt(s.uniform()), t = s.uniform(0, 2 * kPi);
  return mask_point(rho * std::cos(t), rho * std::sin(t));
}

}  // namespace

const std::vector<std::string>& paper_shape_names() {
  static const std::vector<std::string> names = {"cube", "plane-hole", "linked-tori", "cup", "spiral-tube", "head", "mask"};
  return names;
}

bool is_paper_shape(const std::string& name) {
  const std::string base = name.rfind("even-", 0) == 0 ? name.substr(5) : name;
  const auto& names = paper_shape_names();
  return std::find(names.begin(), names.end(), base) != names.end();
}

std::function<P(Sampler&)> paper_random_shape(const std::string& name) {
  const std::map<std::string, std::function<P(Sampler&)>> random = {
      {"cube", random_cube}, {"plane-hole", random_plane_hole}, {"linked-tori", random_linked_tori},
      {"cup", random_cup},   {"spiral-tube", random_spiral_tube}, {"head", random_head},
      {"mask", random_mask}};
  return random.at(name);
}

double paper_shape_spacing(const std::string& name, const P& p) {
  if (name != "head") return 1;
  const double x = std::clamp(p.x / 0.9, -1.0, 1.0);  // the nose only moves points of the dense face
  return std::sqrt(1 + (1 - x) * (kDensityRatio - 1) / 2);
}

double paper_shape_max_spacing(const std::string& name) { return name == "head" ? std::sqrt(kDensityRatio) : 1; }

std::vector<P> paper_shape(const std::string& name, std::size_t n, std::uint64_t seed) {
  const std::map<std::string, std::function<std::vector<P>(std::size_t)>> even = {
      {"even-cube", even_cube}, {"even-plane-hole", even_plane_hole}, {"even-linked-tori", even_linked_tori},
      {"even-cup", even_cup},   {"even-spiral-tube", even_spiral_tube}, {"even-head", even_head},
      {"even-mask", even_mask}};
  if (even.count(name)) return even.at(name)(n);
  const auto random = paper_random_shape(name);
  Sampler sampler(seed);
  std::vector<P> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(random(sampler));
  return out;
}

}  // namespace sdg_examples
