#include "cli/svg_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sdg::cli {

const char* const kRingColour = "#ff8c00";
const char* const kPathColour = "#008c1e";
const char* const kDeletedColour = "#e0202a";
const char* const kBorderColour = "#e0202a";
const char* const kBowtieColour = "#ff8c00";
const char* const kFoldColour = "#00a0a0";

std::string step_colour(int step) {
  switch (step) {
    case 1: return "#000000";
    case 2: return "#1f4fe0";
    case 5: return "#9a2fd8";
    case 6: return "#79d279";
    case 7: return "#00a0a0";
    default: return "#808080";
  }
}

std::string stage_title(int stage) {
  if (stage == 0) return "point set P";
  if (stage == 7) return "reconstruction";
  return "SDG(" + std::to_string(stage) + ")";
}

std::string stage_caption(int stage) {
  switch (stage) {
    case 0: return "the input points";
    case 1: return "Step 1: Euclidean minimum spanning tree";
    case 2: return "Step 2: leaves extended (Rules 1, 2)";
    case 3: return "Step 3: rings (Def. 1) and paths (Def. 2)";
    case 4: return "Step 4: clustering (Rules 3, 4)";
    case 5: return "Step 5: path ends connected (Rules 5, 1, 2)";
    case 6: return "Step 6: associated edges (Rules 6-8, 1, 2)";
    default: return "Step 7: triangle filling (Rules 9-14)";
  }
}

namespace {

struct Projected {
  double x, y, depth;
};

struct Camera {
  double right[3], up[3], towards[3];
  double scale = 1, cx = 0, cy = 0, mx = 0, my = 0;  // screen = (c + scale*(p - m))
  double dmin = 0, dmax = 1;

  Camera(const std::vector<std::array<double, 3>>& points, const View& view, double left, double top, double size) {
    const double az = view.azimuth * M_PI / 180, el = view.elevation * M_PI / 180;
    const double r[3] = {-std::sin(az), std::cos(az), 0};
    const double u[3] = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
    const double t[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    // r, u, t are written in a frame whose third axis is the up axis (a cyclic
    // permutation of x, y, z, so the handedness is kept): slot i is world axis (up + 1 + i) % 3.
    for (int i = 0; i < 3; ++i) {
      const int world = (view.up + 1 + i) % 3;
      right[world] = r[i], up[world] = u[i], towards[world] = t[i];
    }
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const auto& p : points) {
      const double q[3] = {dot(right, p), dot(up, p), dot(towards, p)};
      for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], q[i]), hi[i] = std::max(hi[i], q[i]);
    }
    if (points.empty()) lo[0] = lo[1] = lo[2] = 0, hi[0] = hi[1] = hi[2] = 1;
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
    scale = size / extent;
    mx = (lo[0] + hi[0]) / 2;
    my = (lo[1] + hi[1]) / 2;
    cx = left + size / 2;
    cy = top + size / 2;
    dmin = lo[2];
    dmax = hi[2] > lo[2] ? hi[2] : lo[2] + 1;
  }
  static double dot(const double* a, const std::array<double, 3>& p) { return a[0] * p[0] + a[1] * p[1] + a[2] * p[2]; }
  Projected operator()(const std::array<double, 3>& p) const {
    return {cx + scale * (dot(right, p) - mx), cy - scale * (dot(up, p) - my), dot(towards, p)};
  }
  // 0 far .. 1 near
  double nearness(double depth) const { return (depth - dmin) / (dmax - dmin); }
};

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

struct Stroke {
  std::size_t a, b;
  std::string colour;
  double width;
  bool dashed;
};

void draw_strokes(std::ostringstream& svg, const StageScene& scene, const Camera& camera, std::vector<Stroke> strokes) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const double depth = (camera(scene.points[strokes[i].a]).depth + camera(scene.points[strokes[i].b]).depth) / 2;
    order.push_back({depth, i});
  }
  std::sort(order.begin(), order.end());
  for (const auto& [depth, i] : order) {
    const Stroke& s = strokes[i];
    const Projected p = camera(scene.points[s.a]), q = camera(scene.points[s.b]);
    svg << "<line x1='" << num(p.x) << "' y1='" << num(p.y) << "' x2='" << num(q.x) << "' y2='" << num(q.y)
        << "' stroke='" << s.colour << "' stroke-width='" << num(s.width) << "' stroke-opacity='"
        << num(0.35 + 0.65 * camera.nearness(depth)) << "'" << (s.dashed ? " stroke-dasharray='4 3'" : "") << "/>\n";
  }
}

void draw_points(std::ostringstream& svg, const StageScene& scene, const Camera& camera, double radius) {
  svg << "<g fill='#303030'>\n";
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const Projected p = camera(scene.points[i]);
    svg << "<circle cx='" << num(p.x) << "' cy='" << num(p.y) << "' r='" << num(radius) << "' fill-opacity='"
        << num(0.4 + 0.6 * camera.nearness(p.depth)) << "'/>\n";
  }
  svg << "</g>\n";
}

// The shaded faces, their border edges and the points in no face, all in one
// painter's order (far first), so that the far side's borders stay hidden.
void draw_mesh(std::ostringstream& svg, const StageScene& scene, const Camera& camera, std::size_t count) {
  const auto& f = scene.faces;
  count = std::min(count, f.size());
  const std::vector<std::array<std::size_t, 3>> faces(f.begin(), f.begin() + long(count));
  std::vector<std::pair<double, std::string>> items;
  const double light[3] = {0.35, 0.45, 0.82};  // in camera space (right, up, towards)
  for (const auto& t : faces) {
    const auto &p0 = scene.points[t[0]], &p1 = scene.points[t[1]], &p2 = scene.points[t[2]];
    const double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const std::array<double, 3> n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double shade = 0.3;
    if (len > 0) {
      const double c = (Camera::dot(camera.right, n) * light[0] + Camera::dot(camera.up, n) * light[1] +
                        Camera::dot(camera.towards, n) * light[2]) / len;
      shade = 0.3 + 0.7 * std::abs(c);
    }
    char fill[16];
    std::snprintf(fill, sizeof fill, "#%02x%02x%02x", int(120 + 120 * shade), int(135 + 115 * shade),
                  int(160 + 95 * shade));
    std::string item = "<polygon points='";
    double depth = 0;
    for (std::size_t i : t) {
      const Projected p = camera(scene.points[i]);
      item += num(p.x) + ',' + num(p.y) + ' ';
      depth += p.depth / 3;
    }
    items.push_back({depth, item + "' fill='" + fill + "' stroke='#46505a' stroke-width='0.4' stroke-opacity='0.5'/>"});
  }
  auto edge_item = [&](const std::array<std::size_t, 2>& e, const char* colour) {
    const Projected p = camera(scene.points[e[0]]), q = camera(scene.points[e[1]]);
    // A little nearer than the faces at the edge, so that it lies on top of them.
    const double depth = (p.depth + q.depth) / 2 + 1e-9 * (camera.dmax - camera.dmin);
    items.push_back({depth, "<line x1='" + num(p.x) + "' y1='" + num(p.y) + "' x2='" + num(q.x) + "' y2='" + num(q.y) +
                                "' stroke='" + colour + "' stroke-width='2.2' stroke-linecap='round'/>"});
  };
  for (const auto& e : border_edges(faces)) edge_item(e, kBorderColour);
  for (const auto& e : border_edges(faces, true)) edge_item(e, "#d000d0");
  for (const auto& e : fold_edges(faces)) edge_item(e, kFoldColour);
  for (std::size_t v : bowtie_vertices(faces)) {  // a ring around the vertex, over its faces
    const Projected p = camera(scene.points[v]);
    items.push_back({p.depth + 2e-9 * (camera.dmax - camera.dmin),
                     "<circle cx='" + num(p.x) + "' cy='" + num(p.y) + "' r='4.5' fill='none' stroke='" + kBowtieColour +
                         "' stroke-width='2.2'/>"});
  }
  std::vector<bool> used(scene.points.size(), false);
  for (const auto& t : faces)
    for (std::size_t v : t) used[v] = true;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) {
      const Projected p = camera(scene.points[i]);
      items.push_back({p.depth, "<circle cx='" + num(p.x) + "' cy='" + num(p.y) + "' r='1.4' fill='#303030'/>"});
    }
  std::stable_sort(items.begin(), items.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [depth, item] : items) svg << item << '\n';
}

struct LegendLine {
  std::string colour, label;
  bool dashed = false, dot = false, fill = false;
};

}  // namespace

int choose_up_axis(const std::vector<std::array<double, 3>>& points) {
  if (points.empty()) return 2;
  std::array<double, 3> lo = points[0], hi = points[0];
  for (const auto& p : points)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  std::array<int, 3> order = {0, 1, 2};  // by extent, smallest first
  const auto extent = [&](int i) { return hi[i] - lo[i]; };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return extent(a) < extent(b); });
  if (extent(order[0]) < 0.5 * extent(order[1])) return order[0];
  if (extent(order[2]) >= 1.2 * extent(2)) return order[2];
  return 2;
}

std::string stage_picture_svg(const StageScene& scene, const PictureRequest& request) {
  const int w = request.width, h = request.height;
  const double legend_width = 300, margin = 24;
  const double size = std::min(w - legend_width - 2 * margin, h - 2 * margin);
  const Camera camera(scene.points, request.view, margin, (h - size) / 2, size);
  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h << "' viewBox='0 0 " << w << ' '
      << h << "' font-family='DejaVu Sans, sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  const int k = request.stage;
  std::vector<LegendLine> legend;
  std::string counts;
  if (k == 0) {
    draw_points(svg, scene, camera, 1.8);
    legend.push_back({"#303030", "point", false, true});
    counts = std::to_string(scene.points.size()) + " points";
  } else if (k <= 6) {
    const auto& edges = scene.stages.at(k - 1);
    std::vector<Stroke> strokes;
    std::vector<bool> seen(8, false);
    bool rings = false, paths = false;
    for (const SceneEdge& e : edges) {
      const bool fresh = e.step == k;
      std::string colour = step_colour(e.step);
      if (k == 3 && (e.features & kRing)) colour = kRingColour, rings = true;
      else if (k == 3 && (e.features & kPath)) colour = kPathColour, paths = true;
      else seen[std::min(e.step, 7)] = true;
      strokes.push_back({e.a, e.b, colour, fresh && k > 1 ? 1.7 : 1.0, false});
    }
    const auto deleted = deleted_edges(scene, k);
    for (const SceneEdge& e : deleted) strokes.push_back({e.a, e.b, kDeletedColour, 2.6, true});
    draw_points(svg, scene, camera, 1.1);
    draw_strokes(svg, scene, camera, std::move(strokes));
    static const char* names[] = {"", "SDG(1): EMST edge", "Step 2: leaf extension", "", "", "Step 5: path connection",
                                  "Step 6: associated edge", ""};
    for (int s = 1; s <= 6; ++s)
      if (seen[s]) legend.push_back({step_colour(s), names[s]});
    if (rings) legend.push_back({kRingColour, "ring (Definition 1)"});
    if (paths) legend.push_back({kPathColour, "path (Definition 2)"});
    if (!deleted.empty()) legend.push_back({kDeletedColour, "deleted by Step 4", true});
    counts = std::to_string(edges.size()) + " edges";
    if (!deleted.empty()) counts += ", " + std::to_string(deleted.size()) + " deleted";
  } else {
    draw_mesh(svg, scene, camera, request.faces);
    const std::size_t shown = std::min(request.faces, scene.faces.size());
    std::vector<std::array<std::size_t, 3>> faces(scene.faces.begin(), scene.faces.begin() + long(shown));
    legend.push_back({"#b4c3d7", "face (shaded)", false, false, true});
    legend.push_back({kBorderColour, "border edge (one face)"});
    if (!border_edges(faces, true).empty()) legend.push_back({"#d000d0", "edge of 3 or more faces"});
    if (const auto b = bowtie_vertices(faces); !b.empty())
      legend.push_back({kBowtieColour, std::to_string(b.size()) + " bow-tie vertex(es) (ringed)", false, true});
    if (const auto f = fold_edges(faces); !f.empty())
      legend.push_back({kFoldColour, "orientation fold (" + std::to_string(f.size()) + " edges)"});
    legend.push_back({"#303030", "point in no face", false, true});
    counts = std::to_string(shown) + (shown < scene.faces.size() ? " of " + std::to_string(scene.faces.size()) : "") +
             " faces, " + std::to_string(border_edges(faces).size()) + " border edges";
  }
  // The legend, right of the picture.
  const double lx = w - legend_width + 8;
  double y = 40;
  svg << "<text x='" << lx << "' y='" << y << "' font-size='22' font-weight='bold'>" << stage_title(k) << "</text>\n";
  y += 24;
  svg << "<text x='" << lx << "' y='" << y << "' font-size='13'>" << stage_caption(k) << "</text>\n";
  y += 20;
  svg << "<text x='" << lx << "' y='" << y << "' font-size='13' fill='#555'>" << counts << "</text>\n";
  y += 30;
  for (const LegendLine& l : legend) {
    if (l.dot)
      svg << "<circle cx='" << lx + 14 << "' cy='" << y - 4 << "' r='3' fill='" << l.colour << "'/>\n";
    else if (l.fill)
      svg << "<rect x='" << lx << "' y='" << y - 11 << "' width='28' height='14' fill='" << l.colour
          << "' stroke='#46505a' stroke-width='0.6'/>\n";
    else
      svg << "<line x1='" << lx << "' y1='" << y - 4 << "' x2='" << lx + 28 << "' y2='" << y - 4 << "' stroke='"
          << l.colour << "' stroke-width='3'" << (l.dashed ? " stroke-dasharray='5 3'" : "") << "/>\n";
    svg << "<text x='" << lx + 38 << "' y='" << y << "' font-size='14'>" << l.label << "</text>\n";
    y += 24;
  }
  svg << "<text x='" << lx << "' y='" << h - 16 << "' font-size='11' fill='#777'>view: azimuth "
      << num(request.view.azimuth) << "°, elevation " << num(request.view.elevation) << "° ("
      << "xyz"[request.view.up] << " up)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace sdg::cli
