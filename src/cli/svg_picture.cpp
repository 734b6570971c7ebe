#include "cli/svg_picture.hpp"

#include "cli/picture_caption.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace sdg::cli {

const char* const kRingColour = "#ff8c00";
const char* const kPathColour = "#008c1e";
const char* const kDeletedColour = "#e0202a";
const char* const kBorderColour = "#e0202a";
const char* const kCandidateColour = "#e8008a";
const char* const kWitnessColour = "#f0a800";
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

namespace {

using Point = std::array<double, 3>;
constexpr const char* kContextColour = "#b8b8b8";  // the rest of the graph in "new only" pictures

double dot(const double* a, const Point& p) { return a[0] * p[0] + a[1] * p[1] + a[2] * p[2]; }
double distance(const Point& a, const Point& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return std::string(buffer) == "-0.0" ? "0.0" : buffer;
}

struct Projected {
  double x, y, depth;
};

struct Rect {
  double left, top, width, height;
};

// Orthographic camera: screen = centre + scale * (p - m) in the (right, up)
// plane; depth along `towards` (larger is nearer the viewer).
struct Camera {
  double right[3], up[3], towards[3];
  double scale = 1, cx = 0, cy = 0, mx = 0, my = 0;
  double dmin = 0, dmax = 1;

  Camera(const std::vector<Point>& points, const std::vector<std::size_t>& focus, const View& view, const Rect& rect,
         const Point* ball_centre, double ball_radius) {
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
    for (std::size_t i : focus) {
      const double q[3] = {dot(right, points[i]), dot(up, points[i]), dot(towards, points[i])};
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], q[c]), hi[c] = std::max(hi[c], q[c]);
    }
    if (focus.empty()) lo[0] = lo[1] = lo[2] = 0, hi[0] = hi[1] = hi[2] = 1;
    if (ball_centre) {
      mx = dot(right, *ball_centre), my = dot(up, *ball_centre);
      scale = std::min(rect.width, rect.height) / (2 * std::max(ball_radius, 1e-300));
    } else {
      mx = (lo[0] + hi[0]) / 2, my = (lo[1] + hi[1]) / 2;
      const double ex = std::max(hi[0] - lo[0], 1e-300), ey = std::max(hi[1] - lo[1], 1e-300);
      scale = std::min(rect.width / ex, rect.height / ey);
      if (!std::isfinite(scale) || scale <= 0) scale = 1;
    }
    cx = rect.left + rect.width / 2;
    cy = rect.top + rect.height / 2;
    dmin = lo[2];
    dmax = hi[2] > lo[2] ? hi[2] : lo[2] + 1;
  }
  Projected operator()(const Point& p) const {
    return {cx + scale * (dot(right, p) - mx), cy - scale * (dot(up, p) - my), dot(towards, p)};
  }
  // 0 far .. 1 near (clamped: a zoomed picture has points outside the focus)
  double nearness(double depth) const { return std::clamp((depth - dmin) / (dmax - dmin), 0.0, 1.0); }
};

struct LegendEntry {
  std::string colour, label;
  enum Kind { kLine, kDashed, kDot, kFill, kRing } kind = kLine;
};

// Everything of the drawing in one painter's order.
class Painter {
 public:
  Painter(const StageScene& scene, const PictureRequest& request, const Camera& camera, double bias, double unit)
      : scene_(scene), request_(request), camera_(camera), bias_(bias), unit_(unit) {
    if (!request.around.empty()) {
      centre_ = {0, 0, 0};
      for (std::size_t i : request.around)
        for (int c = 0; c < 3; ++c) centre_[c] += scene.points[i][c] / double(request.around.size());
    }
  }

  // Inside the zoom ball (everything when there is none).
  bool shown(std::size_t i) const {
    return request_.around.empty() || distance(scene_.points[i], centre_) <= request_.radius * (1 + 1e-9);
  }
  template <class Ids>
  bool any_shown(const Ids& ids) const {
    for (std::size_t i : ids)
      if (shown(i)) return true;
    return false;
  }

  void line(std::size_t a, std::size_t b, const std::string& colour, double width, bool dashed, double lift = 0) {
    if (!shown(a) && !shown(b)) return;
    const Projected p = camera_(scene_.points[a]), q = camera_(scene_.points[b]);
    const double depth = (p.depth + q.depth) / 2 + bias_ + lift;
    items_.push_back({depth, "<line x1='" + num(p.x) + "' y1='" + num(p.y) + "' x2='" + num(q.x) + "' y2='" + num(q.y) +
                                 "' stroke='" + colour + "' stroke-width='" + num(width * unit_) + "' stroke-opacity='" +
                                 num(0.45 + 0.55 * camera_.nearness(depth - bias_)) + "' stroke-linecap='round'" +
                                 (dashed ? " stroke-dasharray='" + num(4 * unit_) + " " + num(3 * unit_) + "'" : "") +
                                 "/>"});
  }
  void point(std::size_t i, double radius, const std::string& colour) {
    if (!shown(i)) return;
    const Projected p = camera_(scene_.points[i]);
    items_.push_back({p.depth + bias_, "<circle cx='" + num(p.x) + "' cy='" + num(p.y) + "' r='" + num(radius * unit_) +
                                           "' fill='" + colour + "' fill-opacity='" +
                                           num(0.45 + 0.55 * camera_.nearness(p.depth)) + "'/>"});
  }
  void face(const std::array<std::size_t, 3>& t, const std::string& fill, const std::string& stroke, double lift = 0) {
    if (!any_shown(t)) return;
    std::string item = "<polygon points='";
    double depth = 0;
    for (std::size_t i : t) {
      const Projected p = camera_(scene_.points[i]);
      item += num(p.x) + ',' + num(p.y) + ' ';
      depth += p.depth / 3;
    }
    items_.push_back({depth + lift, item + "' fill='" + fill + "' " + stroke + "/>"});
  }
  // A ring around a point, in the depth order (hidden behind nearer faces).
  void ring(std::size_t i, double radius, const std::string& colour, double lift) {
    if (!shown(i)) return;
    const Projected p = camera_(scene_.points[i]);
    items_.push_back({p.depth + bias_ + lift, "<circle cx='" + num(p.x) + "' cy='" + num(p.y) + "' r='" +
                                                  num(radius * unit_) + "' fill='none' stroke='" + colour +
                                                  "' stroke-width='" + num(2.2 * unit_) + "'/>"});
  }
  // A white face: hides what is behind it (hidden-line removal by painter's order).
  void occluder(const std::array<std::size_t, 3>& t) {
    face(t, "#ffffff", "stroke='#ffffff' stroke-width='0.8' stroke-linejoin='round'");
  }
  void shaded_face(const std::array<std::size_t, 3>& t, bool pale) {
    const Point &p0 = scene_.points[t[0]], &p1 = scene_.points[t[1]], &p2 = scene_.points[t[2]];
    const double u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const Point n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double light[3] = {0.35, 0.45, 0.82};  // in camera space (right, up, towards)
    double shade = 0.3;
    if (len > 0)
      shade = 0.3 + 0.7 * std::abs((dot(camera_.right, n) * light[0] + dot(camera_.up, n) * light[1] +
                                    dot(camera_.towards, n) * light[2]) / len);
    char fill[16];
    if (pale)
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", int(215 + 30 * shade), int(218 + 30 * shade), int(222 + 30 * shade));
    else
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", int(120 + 120 * shade), int(135 + 115 * shade), int(160 + 95 * shade));
    face(t, fill, "stroke='#46505a' stroke-width='0.4' stroke-opacity='0.5'");
  }

  // A mark drawn over everything (not part of the depth order).
  void on_top(const std::string& item) { top_.push_back(item); }

  std::string finish() {
    std::stable_sort(items_.begin(), items_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::string out;
    for (const auto& [depth, item] : items_) out += item + '\n';
    for (const auto& item : top_) out += item + '\n';
    return out;
  }
  const Camera& camera() const { return camera_; }
  double unit() const { return unit_; }

 private:
  const StageScene& scene_;
  const PictureRequest& request_;
  const Camera& camera_;
  double bias_, unit_;
  Point centre_{};
  std::vector<std::pair<double, std::string>> items_;
  std::vector<std::string> top_;
};

using EdgeSet = std::set<std::array<std::size_t, 2>>;

std::array<std::size_t, 2> key(std::size_t a, std::size_t b) { return {std::min(a, b), std::max(a, b)}; }

// A ring around the middle of each of a few edges, so that they are found.
void ring_edges(Painter& painter, const StageScene& scene, const std::vector<SceneEdge>& edges,
                const std::string& colour) {
  for (const SceneEdge& e : edges) {
    if (!painter.shown(e.a) && !painter.shown(e.b)) continue;
    const Projected p = painter.camera()(scene.points[e.a]), q = painter.camera()(scene.points[e.b]);
    const double r = std::clamp(0.6 * std::hypot(p.x - q.x, p.y - q.y), 9.0, 16.0) * painter.unit();
    painter.on_top("<circle cx='" + num((p.x + q.x) / 2) + "' cy='" + num((p.y + q.y) / 2) + "' r='" + num(r) +
                   "' fill='none' stroke='" + colour + "' stroke-width='" + num(1.6 * painter.unit()) + "'/>");
  }
}

// The faces of the mesh as shown (insertion order), as a set for look-ups.
std::set<std::array<std::size_t, 3>> sorted_faces(const std::vector<std::array<std::size_t, 3>>& faces) {
  std::set<std::array<std::size_t, 3>> out;
  for (auto f : faces) {
    std::sort(f.begin(), f.end());
    out.insert(f);
  }
  return out;
}

void draw_highlights(Painter& painter, const StageScene& scene, const PictureRequest& request, const EdgeSet& present,
                     const std::vector<std::array<std::size_t, 3>>& faces_shown) {
  const auto faces = sorted_faces(faces_shown);
  const double u = painter.unit();
  for (const Highlight& h : request.highlights) {
    const std::string colour = h.role == Highlight::Role::kWitness ? kWitnessColour : kCandidateColour;
    std::vector<Projected> p;
    for (std::size_t i : h.ids) p.push_back(painter.camera()(scene.points.at(i)));
    if (h.ids.size() == 1) {
      painter.on_top("<circle cx='" + num(p[0].x) + "' cy='" + num(p[0].y) + "' r='" + num(7 * u) +
                     "' fill='none' stroke='" + colour + "' stroke-width='" + num(2.6 * u) + "'/>");
      continue;
    }
    std::string points;
    for (const Projected& q : p) points += num(q.x) + ',' + num(q.y) + ' ';
    bool dashed = false;
    if (h.ids.size() == 2) dashed = !present.count(key(h.ids[0], h.ids[1]));
    if (h.ids.size() == 3) {
      std::array<std::size_t, 3> t = {h.ids[0], h.ids[1], h.ids[2]};
      std::sort(t.begin(), t.end());
      dashed = !faces.count(t);
      painter.on_top("<polygon points='" + points + "' fill='" + colour + "' fill-opacity='0.28' stroke='none'/>");
    }
    const std::string dash = dashed ? " stroke-dasharray='" + num(7 * u) + " " + num(4 * u) + "'" : "";
    const char* shape = h.ids.size() == 2 ? "polyline" : "polygon";
    painter.on_top(std::string("<") + shape + " points='" + points + "' fill='none' stroke='" + colour +
                   "' stroke-width='" + num((h.ids.size() == 2 ? 4.2 : 3) * u) +
                   "' stroke-linejoin='round' stroke-linecap='round' stroke-opacity='0.9'" + dash + "/>");
  }
}

void draw_labels(Painter& painter, const StageScene& scene, const PictureRequest& request,
                 const std::vector<bool>& drawn) {
  const double u = painter.unit();
  auto text = [&](std::size_t i, const std::string& s, double size, bool bold) {
    const Projected p = painter.camera()(scene.points[i]);
    painter.on_top("<text x='" + num(p.x + 3.5 * u) + "' y='" + num(p.y - 3.5 * u) + "' font-size='" + num(size) + "'" +
                   (bold ? " font-weight='bold'" : "") +
                   " fill='#102040' stroke='#ffffff' stroke-width='3' stroke-opacity='0.85' paint-order='stroke'>" +
                   xml_escape(s) + "</text>");
  };
  const double base = request.slide ? 15 : 11;
  if (request.labels)
    for (std::size_t i = 0; i < scene.points.size(); ++i)
      if (drawn[i] && painter.shown(i) && !request.names.count(i)) text(i, std::to_string(i), base, false);
  for (const auto& [i, name] : request.names)
    if (i < scene.points.size() && painter.shown(i)) text(i, name, base * 1.45, true);
}

struct Drawing {
  std::string body;
  std::vector<LegendEntry> legend;
};

std::string drawing_counts(const StageScene& scene, const PictureRequest& request) {
  const int k = request.stage;
  if (k == 0) return std::to_string(scene.points.size()) + " points";
  if (k <= 6) {
    if (k > int(scene.stages.size())) return "";
    const std::size_t deleted = deleted_edges(scene, k).size();
    return std::to_string(scene.stages[std::size_t(k - 1)].size()) + " edges" +
           (deleted ? ", " + std::to_string(deleted) + " deleted" : "");
  }
  const std::size_t shown = std::min(request.faces, scene.faces.size());
  return std::to_string(shown) + (shown < scene.faces.size() ? " of " + std::to_string(scene.faces.size()) : "") +
         " faces";
}

Drawing draw_stage(const StageScene& scene, const PictureRequest& request, const Camera& camera, double bias,
                   double unit) {
  Painter painter(scene, request, camera, bias, unit);
  Drawing out;
  const int k = request.stage;
  EdgeSet present;
  std::vector<bool> drawn(scene.points.size(), false);
  const bool occlude = request.occlude && !scene.faces.empty() && k < 7;
  if (occlude)
    for (const auto& f : scene.faces) painter.occluder(f);
  const double point_radius = k == 0 ? 1.8 : 1.1;
  std::vector<std::array<std::size_t, 3>> faces_shown;
  if (k == 0) {
    for (std::size_t i = 0; i < scene.points.size(); ++i) painter.point(i, point_radius, "#303030"), drawn[i] = true;
    out.legend.push_back({"#303030", "point", LegendEntry::kDot});
  } else if (k <= 6) {
    const auto& edges = scene.stages.at(k - 1);
    std::vector<std::size_t> per_step(8, 0);
    std::size_t rings = 0, paths = 0;
    std::vector<SceneEdge> fresh;
    for (const SceneEdge& e : edges) {
      present.insert({e.a, e.b});
      const bool is_fresh = e.step == k && k > 1;
      std::string colour = step_colour(e.step);
      bool feature = false;
      if (k == 3 && (e.features & kRing)) colour = kRingColour, ++rings, feature = true;
      else if (k == 3 && (e.features & kPath)) colour = kPathColour, ++paths, feature = true;
      else ++per_step[std::min(e.step, 7)];
      if (is_fresh) fresh.push_back(e);
      const bool context = request.new_only && !is_fresh && !feature;
      painter.line(e.a, e.b, context ? kContextColour : colour, context ? 0.8 : is_fresh ? 2.2 : 1.0, false,
                   is_fresh ? bias : 0);
    }
    for (std::size_t i = 0; i < scene.points.size(); ++i) painter.point(i, point_radius, "#303030"), drawn[i] = true;
    const auto deleted = deleted_edges(scene, k);
    for (const SceneEdge& e : deleted) painter.line(e.a, e.b, kDeletedColour, 2.6, true, bias);
    const bool few_fresh = !fresh.empty() && fresh.size() <= 12, few_deleted = !deleted.empty() && deleted.size() <= 12;
    if (few_fresh) ring_edges(painter, scene, fresh, step_colour(k));
    if (few_deleted) ring_edges(painter, scene, deleted, kDeletedColour);
    static const char* names[] = {"", "SDG(1): EMST edge", "Step 2: leaf extension", "", "", "Step 5: path connection",
                                  "Step 6: associated edge", "Step 7: closing edge"};
    for (int s = 1; s <= 7; ++s)
      if (per_step[s]) {
        const bool context = request.new_only && s != k;
        std::string label = std::string(names[s]) + " (" + std::to_string(per_step[s]) +
                            (few_fresh && s == k ? ", ringed" : "") + ")";
        out.legend.push_back({context ? kContextColour : step_colour(s), label});
      }
    if (rings) out.legend.push_back({kRingColour, "ring edge, Definition 1 (" + std::to_string(rings) + ")"});
    if (paths) out.legend.push_back({kPathColour, "path edge, Definition 2 (" + std::to_string(paths) + ")"});
    if (!deleted.empty())
      out.legend.push_back({kDeletedColour,
                            "deleted by Step 4 (" + std::to_string(deleted.size()) + (few_deleted ? ", ringed" : "") + ")",
                            LegendEntry::kDashed});
  } else {
    const std::size_t shown = std::min(request.faces, scene.faces.size());
    faces_shown.assign(scene.faces.begin(), scene.faces.begin() + long(shown));
    const std::size_t before = request.new_only ? std::min(request.faces_before, shown) : 0;
    for (std::size_t f = 0; f < shown; ++f) painter.shaded_face(scene.faces[f], f < before);
    for (const auto& f : faces_shown)
      for (int i = 0; i < 3; ++i) present.insert(key(f[i], f[(i + 1) % 3])), drawn[f[i]] = true;
    // Edges a little nearer than the faces at them, so that they lie on top.
    const double lift = 1e-9 * (camera.dmax - camera.dmin);
    for (const auto& e : border_edges(faces_shown)) painter.line(e[0], e[1], kBorderColour, 2.2, false, lift - bias);
    const auto heavy = border_edges(faces_shown, true);
    for (const auto& e : heavy) painter.line(e[0], e[1], "#d000d0", 2.2, false, lift - bias);
    const auto folds = fold_edges(faces_shown);
    for (const auto& e : folds) painter.line(e[0], e[1], kFoldColour, 2.2, false, lift - bias);
    const auto bowties = bowtie_vertices(faces_shown);
    for (std::size_t v : bowties) painter.ring(v, 4.5, kBowtieColour, 2 * lift - bias);
    // The wire frame SDG(6) where no face covers it yet (all of it before the first face).
    std::size_t wire = 0;
    if (scene.stages.size() >= 6)
      for (const SceneEdge& e : scene.stages[5])
        if (!present.count({e.a, e.b})) painter.line(e.a, e.b, step_colour(e.step), 0.9, false), ++wire;
    std::size_t unused = 0;
    for (std::size_t i = 0; i < scene.points.size(); ++i)
      if (!drawn[i]) painter.point(i, 1.4, "#303030"), drawn[i] = true, ++unused;
    if (before > 0) {
      out.legend.push_back({"#e2e5ea", "faces before (" + std::to_string(before) + ")", LegendEntry::kFill});
      out.legend.push_back({"#b4c3d7", "new faces (" + std::to_string(shown - before) + ")", LegendEntry::kFill});
    } else {
      out.legend.push_back({"#b4c3d7", "face (shaded)", LegendEntry::kFill});
    }
    out.legend.push_back({kBorderColour, "border edge, one face (" + std::to_string(border_edges(faces_shown).size()) + ")"});
    if (wire) out.legend.push_back({"#404040", "SDG(6) edge in no face (" + std::to_string(wire) + ")"});
    if (!bowties.empty())
      out.legend.push_back({kBowtieColour, std::to_string(bowties.size()) + " bow-tie vertex(es) (ringed)",
                            LegendEntry::kRing});
    if (!folds.empty())
      out.legend.push_back({kFoldColour, "orientation fold (" + std::to_string(folds.size()) + " edges)"});
    if (!heavy.empty()) out.legend.push_back({"#d000d0", "edge of 3 or more faces (" + std::to_string(heavy.size()) + ")"});
    if (unused) out.legend.push_back({"#303030", "point in no face (" + std::to_string(unused) + ")", LegendEntry::kDot});
  }
  if (occlude) out.legend.push_back({"#ffffff", "hidden lines removed (by the mesh)", LegendEntry::kFill});
  draw_highlights(painter, scene, request, present, faces_shown);
  bool candidates = false, witnesses = false;
  for (const Highlight& h : request.highlights) (h.role == Highlight::Role::kWitness ? witnesses : candidates) = true;
  if (candidates)
    out.legend.push_back({kCandidateColour, request.highlight_label.empty() ? "highlighted" : request.highlight_label});
  if (witnesses)
    out.legend.push_back({kWitnessColour, request.witness_label.empty() ? "witness" : request.witness_label});
  draw_labels(painter, scene, request, drawn);
  out.body = painter.finish();
  return out;
}

// Text widths estimated for DejaVu Sans (the pictures' font): 0.6 em per character.
double text_width(const std::string& s, double size) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xc0) != 0x80;
  return 0.6 * size * double(n);
}

}  // namespace

double typical_length(const StageScene& scene) {
  std::vector<double> lengths;
  if (!scene.stages.empty())
    for (const SceneEdge& e : scene.stages[0]) lengths.push_back(distance(scene.points[e.a], scene.points[e.b]));
  else
    for (const auto& f : scene.faces) lengths.push_back(distance(scene.points[f[0]], scene.points[f[1]]));
  if (lengths.empty()) return 0;
  std::nth_element(lengths.begin(), lengths.begin() + long(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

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
  const double w = request.width, h = request.height, margin = 14;
  const double f = request.slide ? 1.45 : 1.0;  // type size factor
  const int k = request.stage;
  // The header: title and caption, then the story lines.
  const std::string title = request.title.empty() ? stage_title(k) : request.title;
  const std::string caption = request.caption.empty() ? stage_caption(k, request.disabled) : request.caption;
  const double title_size = 21 * f, caption_size = 13.5 * f, story_size = 12.5 * f, legend_size = 12.5 * f,
               note_size = 11 * f;
  std::ostringstream head;
  double y = margin + title_size;
  head << "<text x='" << num(margin) << "' y='" << num(y) << "' font-size='" << num(title_size)
       << "' font-weight='bold'>" << xml_escape(title) << "</text>\n";
  double x = margin + text_width(title, title_size) * 1.08 + 14;
  const std::string counts = drawing_counts(scene, request);
  const std::string line = counts.empty() ? caption : caption + "\u2002·\u2002" + counts;
  if (x + text_width(line, caption_size) > w - margin) x = margin, y += caption_size * 1.5;
  head << "<text x='" << num(x) << "' y='" << num(y) << "' font-size='" << num(caption_size) << "'>"
       << xml_escape(caption) << "<tspan fill='#666'>" << xml_escape(counts.empty() ? "" : "\u2002·\u2002" + counts)
       << "</tspan></text>\n";
  const std::size_t story_chars = std::size_t(std::max(20.0, (w - 2 * margin) / (0.6 * story_size)));
  y += 4;
  for (const std::string& sentence : request.story)
    for (const std::string& line : wrap_words(sentence, story_chars)) {
      y += story_size * 1.35;
      head << "<text x='" << num(margin) << "' y='" << num(y) << "' font-size='" << num(story_size)
           << "' fill='#202830'>" << xml_escape(line) << "</text>\n";
    }
  const double header = y + 10;

  // The band below: legend entries in rows, then the notes.
  const double unit = request.slide ? 1.3 : 1.0;
  const StageScene& s = scene;
  const Rect probe{margin, header, w - 2 * margin, h - header - margin};
  // The legend depends on the drawing, the drawing area on the legend's height: lay the legend out from a
  // first drawing's entries (the entries do not depend on the area).
  const double length = typical_length(s);
  auto camera_for = [&](const Rect& rect) {
    std::vector<std::size_t> focus;
    Point centre{0, 0, 0};
    if (!request.around.empty()) {
      for (std::size_t i : request.around)
        for (int c = 0; c < 3; ++c) centre[c] += s.points.at(i)[c] / double(request.around.size());
      for (std::size_t i = 0; i < s.points.size(); ++i)
        if (distance(s.points[i], centre) <= request.radius) focus.push_back(i);
    } else {
      for (std::size_t i = 0; i < s.points.size(); ++i) focus.push_back(i);
    }
    return Camera(s.points, focus, request.view, rect, request.around.empty() ? nullptr : &centre, request.radius);
  };
  const double bias = 0.4 * length;
  std::vector<LegendEntry> legend = draw_stage(s, request, camera_for(probe), bias, unit).legend;
  std::vector<std::pair<double, double>> at;  // per entry: x, row
  {
    double lx = margin;
    int row = 0;
    for (const LegendEntry& e : legend) {
      const double width = 40 * f + text_width(e.label, legend_size) + 18 * f;
      if (lx + width > w - margin && lx > margin) lx = margin, ++row;
      at.push_back({lx, double(row)});
      lx += width;
    }
  }
  const double rows = legend.empty() ? 0 : at.back().second + 1;
  const std::size_t note_chars = std::size_t(std::max(20.0, (w - 2 * margin) / (0.6 * note_size)));
  std::vector<std::string> notes;
  for (const std::string& n : request.notes)
    for (const std::string& line : wrap_words(n, note_chars)) notes.push_back(line);
  std::string view_note = "view: azimuth " + num(request.view.azimuth) + "°, elevation " +
                          num(request.view.elevation) + "° (" + "xyz"[request.view.up] + " up)";
  if (!request.around.empty()) {
    view_note += "; within " + num(request.radius) + " of ";
    view_note += request.around.size() == 1 ? "point " + std::to_string(request.around[0]) : "the highlighted element";
  }
  notes.push_back(view_note);
  const double band = rows * legend_size * 1.7 + double(notes.size()) * note_size * 1.4 + 12;
  const Rect area{margin, header, w - 2 * margin, std::max(60.0, h - header - band - margin)};
  const double pad = 0.05 * std::min(area.width, area.height) + 8;  // room for marks and labels at the rim
  const Camera camera = camera_for({area.left + pad, area.top + pad, area.width - 2 * pad, area.height - 2 * pad});
  Drawing drawing = draw_stage(s, request, camera, bias, unit);

  std::ostringstream svg;
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << request.width << "' height='" << request.height
      << "' viewBox='0 0 " << request.width << ' ' << request.height << "' font-family='DejaVu Sans, sans-serif'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n"
      << "<clipPath id='area'><rect x='" << num(area.left) << "' y='" << num(area.top) << "' width='" << num(area.width)
      << "' height='" << num(area.height) << "'/></clipPath>\n<g clip-path='url(#area)'>\n"
      << drawing.body << "</g>\n"
      << head.str();
  double by = area.top + area.height + legend_size * 1.5;
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const LegendEntry& e = legend[i];
    const double lx = at[i].first, ly = by + at[i].second * legend_size * 1.7;
    const double sw = 30 * f;
    switch (e.kind) {
      case LegendEntry::kDot:
        svg << "<circle cx='" << num(lx + sw / 2) << "' cy='" << num(ly - 4 * f) << "' r='" << num(3 * f) << "' fill='"
            << e.colour << "'/>\n";
        break;
      case LegendEntry::kRing:
        svg << "<circle cx='" << num(lx + sw / 2) << "' cy='" << num(ly - 4 * f) << "' r='" << num(4.5 * f)
            << "' fill='none' stroke='" << e.colour << "' stroke-width='2.2'/>\n";
        break;
      case LegendEntry::kFill:
        svg << "<rect x='" << num(lx) << "' y='" << num(ly - 11 * f) << "' width='" << num(sw) << "' height='"
            << num(13 * f) << "' fill='" << e.colour << "' stroke='#46505a' stroke-width='0.6'/>\n";
        break;
      default:
        svg << "<line x1='" << num(lx) << "' y1='" << num(ly - 4 * f) << "' x2='" << num(lx + sw) << "' y2='"
            << num(ly - 4 * f) << "' stroke='" << e.colour << "' stroke-width='" << num(3 * f) << "'"
            << (e.kind == LegendEntry::kDashed ? " stroke-dasharray='5 3'" : "") << "/>\n";
    }
    svg << "<text x='" << num(lx + sw + 8 * f) << "' y='" << num(ly) << "' font-size='" << num(legend_size) << "'>"
        << xml_escape(e.label) << "</text>\n";
  }
  double ny = by + (rows > 0 ? rows - 1 : -1) * legend_size * 1.7 + note_size * 1.6;
  for (const std::string& n : notes) {
    svg << "<text x='" << num(margin) << "' y='" << num(ny) << "' font-size='" << num(note_size) << "' fill='#666'>"
        << xml_escape(n) << "</text>\n";
    ny += note_size * 1.4;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace sdg::cli
