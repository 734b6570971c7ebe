// `sdg diff A.mesh B.mesh [--points IN] [--trace TRACE] [--json]`: compares two
// reconstructions of the same points (e.g. another implementation's against
// sdg's). Vertices are matched by their exact coordinates to the points of IN
// (default: A's vertices), so meshes that number or duplicate vertices
// differently compare; faces are unordered triples. Lists the faces only in
// A and only in B; with the trace of sdg's run, each such face gets the
// reason sdg does not have it (the rule that refused its edge pairs, or that
// they were never considered) or the note that sdg inserted it. Exit status:
// 0 the face sets are equal, 1 they differ, 2 bad usage or input.
#include "cli/commands.hpp"
#include "cli/explain_story.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <tuple>

namespace sdg::cli {
namespace {

struct DiffOptions {
  std::string a, b, points, trace;
  bool json = false;
};

struct PointLess {
  bool operator()(const Point3& p, const Point3& q) const {
    if (p.x != q.x) return p.x < q.x;
    if (p.y != q.y) return p.y < q.y;
    return p.z < q.z;
  }
};

std::set<Triangle> faces_of(const std::string& path, const std::map<Point3, std::size_t, PointLess>& reference) {
  const RawMesh mesh = read_mesh_file(path);
  std::set<Triangle> out;
  for (const auto& f : mesh.faces) {
    if (f.size() != 3) throw InputError(path + ": a face with " + std::to_string(f.size()) + " corners");
    std::size_t v[3];
    for (int i = 0; i < 3; ++i) {
      const auto it = reference.find(mesh.vertices[f[i]]);
      if (it == reference.end())
        throw InputError(path + ": vertex " + std::to_string(f[i]) + " is not one of the reference points");
      v[i] = it->second;
    }
    out.insert(make_triangle(v[0], v[1], v[2]));
  }
  return out;
}

int run_diff(const DiffOptions& o) {
  std::map<Point3, std::size_t, PointLess> reference;
  const auto vertices = read_mesh_file(o.points.empty() ? o.a : o.points).vertices;
  for (std::size_t i = 0; i < vertices.size(); ++i) reference.emplace(vertices[i], i);
  const std::set<Triangle> a = faces_of(o.a, reference), b = faces_of(o.b, reference);
  std::unique_ptr<TraceIndex> index;
  if (!o.trace.empty()) index = std::make_unique<TraceIndex>(read_trace_file(o.trace));
  nlohmann::json report = {{"a", {{"file", o.a}, {"faces", a.size()}}}, {"b", {{"file", o.b}, {"faces", b.size()}}}};
  std::size_t common = 0;
  for (const Triangle& t : a) common += b.count(t);
  report["common"] = common;
  auto only = [&](const std::set<Triangle>& x, const std::set<Triangle>& y) {
    nlohmann::json list = nlohmann::json::array();
    for (const Triangle& t : x) {
      if (y.count(t)) continue;
      nlohmann::json entry = {{"face", t}};
      if (index) entry["sdg"] = refusal(*index, t)["reason"];
      list.push_back(entry);
    }
    return list;
  };
  report["only_in_a"] = only(a, b);
  report["only_in_b"] = only(b, a);
  const bool equal = report["only_in_a"].empty() && report["only_in_b"].empty();
  report["equal"] = equal;
  if (o.json) {
    std::cout << report.dump(2) << '\n';
  } else {
    std::cout << "A " << o.a << ": " << a.size() << " faces; B " << o.b << ": " << b.size() << " faces; " << common
              << " common, " << report["only_in_a"].size() << " only in A, " << report["only_in_b"].size()
              << " only in B\n";
    for (const char* side : {"only_in_a", "only_in_b"}) {
      if (report[side].empty()) continue;
      std::cout << (side[8] == 'a' ? "only in A:\n" : "only in B:\n");
      for (const auto& e : report[side]) {
        std::cout << "  " << e["face"][0] << ' ' << e["face"][1] << ' ' << e["face"][2];
        if (e.contains("sdg")) std::cout << ": " << e["sdg"].get<std::string>();
        std::cout << '\n';
      }
    }
  }
  return equal ? 0 : 1;
}

}  // namespace

Runner add_diff_command(CLI::App& app) {
  auto* sub = app.add_subcommand("diff", "Compare two reconstructions of the same points face by face");
  sub->footer("Exit status: 0 the same faces, 1 different faces, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg diff mesh.ply other.off --points points.xyz --trace trace.jsonl");
  auto o = std::make_shared<DiffOptions>();
  sub->add_option("a", o->a, "First mesh (.off, .ply, .obj)")->required();
  sub->add_option("b", o->b, "Second mesh")->required();
  sub->add_option("--points", o->points, "The input points; face indices refer to them (default: A's vertices)");
  sub->add_option("--trace", o->trace, "The trace of sdg's run: why sdg lacks a face the other mesh has");
  sub->add_flag("--json", o->json, "Write the comparison as JSON");
  return [o] { return run_diff(*o); };
}

}  // namespace sdg::cli
