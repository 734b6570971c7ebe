// `sdg diff A B [--points IN] [--trace TRACE] [--json]`: compares two
// reconstructions of the same points (e.g. another implementation's against
// sdg's), meshes or stage graphs. Vertices are matched by their exact
// coordinates to the points of IN (default: A's vertices), so files that
// number or duplicate vertices differently compare; faces are unordered
// triples, edges unordered pairs. Lists the faces only in A and only in B;
// when either file is a graph (.obj "l" or .ply "edge" elements, as `sdg
// reconstruct --stages-dir` writes them) also the edges only in A and only in
// B, a mesh standing for the edges of its faces. With the trace of sdg's run
// each such face gets the reason sdg does not have it (the rule that refused
// its edge pairs, or that they were never considered) or the note that sdg
// inserted it, and each such edge the decisions on it. Exit status: 0 the
// face sets (and edge sets) are equal, 1 they differ, 2 bad usage or input.
#include "cli/commands.hpp"
#include "cli/explain_story.hpp"
#include "cli/graph_edges.hpp"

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

// The faces and edges of a file, in reference indices.
struct Elements {
  std::set<Triangle> faces;
  std::set<Edge> edges;  // the graph's edges; empty for a mesh
};

Elements elements_of(const std::string& path, const std::map<Point3, std::size_t, PointLess>& reference) {
  const RawMesh mesh = read_mesh_file(path);
  auto ref = [&](std::size_t v) {
    const auto it = reference.find(mesh.vertices[v]);
    if (it == reference.end())
      throw InputError(path + ": vertex " + std::to_string(v) + " is not one of the reference points");
    return it->second;
  };
  Elements out;
  for (const auto& f : mesh.faces) {
    if (f.size() != 3) throw InputError(path + ": a face with " + std::to_string(f.size()) + " corners");
    out.faces.insert(make_triangle(ref(f[0]), ref(f[1]), ref(f[2])));
  }
  for (const GraphLine& l : read_graph_lines(path, mesh.vertices.size()))
    out.edges.insert(make_edge(ref(l.edge[0]), ref(l.edge[1])));
  return out;
}

std::set<Edge> face_edges(const std::set<Triangle>& faces) {
  std::set<Edge> out;
  for (const Triangle& t : faces)
    out.insert({make_edge(t[0], t[1]), make_edge(t[0], t[2]), make_edge(t[1], t[2])});
  return out;
}

// The decisions of the trace on an edge, in a line: how it came and went.
std::string edge_reason(const TraceIndex& index, const Edge& e) {
  std::string out;
  for (std::size_t i : index.events_of_edge(e)) {
    const TraceEvent& x = index.events()[i];
    if (x.step == 1 && !x.accepted) continue;  // Kruskal's cycle rejections
    out += (out.empty() ? "" : "; ") + event_sentence(x);
  }
  for (std::size_t i : index.step7_events_at_edge(e)) {  // the face whose edge pair it closed
    const TraceEvent& x = index.events()[i];
    if (x.accepted && x.candidate.size() == 3 && make_edge(x.candidate[1], x.candidate[2]) == e) {
      out += (out.empty() ? "" : "; ") + std::string("the closing edge of ") + event_sentence(x) + " (trace line " +
             std::to_string(x.line) + ")";
      break;
    }
  }
  std::string stages;
  for (int k = 1; k <= 7; ++k)
    if (index.stage_edges(k).count(e)) stages += k == 7 ? " the graph after Step 7" : " SDG(" + std::to_string(k) + ")";
  if (out.empty()) out = "no decision on it in the trace";
  return out + (stages.empty() ? "; in no stage" : "; in" + stages);
}

template <class Element>
std::size_t common_count(const std::set<Element>& a, const std::set<Element>& b) {
  std::size_t n = 0;
  for (const Element& x : a) n += b.count(x);
  return n;
}

void print_list(const nlohmann::json& list, const char* title) {
  if (list.empty()) return;
  std::cout << title << '\n';
  for (const auto& e : list) {
    const auto& ids = e.contains("face") ? e["face"] : e["edge"];
    std::cout << ' ';
    for (const auto& i : ids) std::cout << ' ' << i.get<std::size_t>();
    if (e.contains("sdg")) std::cout << ": " << e["sdg"].get<std::string>();
    std::cout << '\n';
  }
}

int run_diff(const DiffOptions& o) {
  std::map<Point3, std::size_t, PointLess> reference;
  const auto vertices = read_mesh_file(o.points.empty() ? o.a : o.points).vertices;
  for (std::size_t i = 0; i < vertices.size(); ++i) reference.emplace(vertices[i], i);
  Elements a = elements_of(o.a, reference), b = elements_of(o.b, reference);
  std::unique_ptr<TraceIndex> index;
  if (!o.trace.empty()) index = std::make_unique<TraceIndex>(read_trace_file(o.trace));
  nlohmann::json report = {{"a", {{"file", o.a}, {"faces", a.faces.size()}}},
                           {"b", {{"file", o.b}, {"faces", b.faces.size()}}}};
  report["common"] = common_count(a.faces, b.faces);
  auto only_faces = [&](const std::set<Triangle>& x, const std::set<Triangle>& y) {
    nlohmann::json list = nlohmann::json::array();
    for (const Triangle& t : x) {
      if (y.count(t)) continue;
      nlohmann::json entry = {{"face", t}};
      if (index) entry["sdg"] = refusal(*index, t)["reason"];
      list.push_back(entry);
    }
    return list;
  };
  const bool graphs = !a.edges.empty() || !b.edges.empty();
  // A graph has no faces: against a mesh only the edges compare.
  const bool faces = !graphs || (!a.faces.empty() && !b.faces.empty()) || (a.faces.empty() && b.faces.empty());
  report["only_in_a"] = faces ? only_faces(a.faces, b.faces) : nlohmann::json::array();
  report["only_in_b"] = faces ? only_faces(b.faces, a.faces) : nlohmann::json::array();
  report["faces_compared"] = faces;
  bool equal = report["only_in_a"].empty() && report["only_in_b"].empty();
  if (graphs) {  // a mesh stands for the edges of its faces
    const bool a_mesh = a.edges.empty(), b_mesh = b.edges.empty();
    if (a_mesh) a.edges = face_edges(a.faces);
    if (b_mesh) b.edges = face_edges(b.faces);
    auto only_edges = [&](const std::set<Edge>& x, const std::set<Edge>& y) {
      nlohmann::json list = nlohmann::json::array();
      for (const Edge& e : x) {
        if (y.count(e)) continue;
        nlohmann::json entry = {{"edge", {e.first, e.second}}};
        if (index) entry["sdg"] = edge_reason(*index, e);
        list.push_back(entry);
      }
      return list;
    };
    report["edges"] = {{"a", a.edges.size()},
                       {"b", b.edges.size()},
                       {"a_from_faces", a_mesh},
                       {"b_from_faces", b_mesh},
                       {"common", common_count(a.edges, b.edges)},
                       {"only_in_a", only_edges(a.edges, b.edges)},
                       {"only_in_b", only_edges(b.edges, a.edges)}};
    equal = equal && report["edges"]["only_in_a"].empty() && report["edges"]["only_in_b"].empty();
  }
  report["equal"] = equal;
  if (o.json) {
    std::cout << report.dump(2) << '\n';
    return equal ? 0 : 1;
  }
  if (faces && (!graphs || !a.faces.empty())) {
    std::cout << "A " << o.a << ": " << a.faces.size() << " faces; B " << o.b << ": " << b.faces.size() << " faces; "
              << report["common"] << " common, " << report["only_in_a"].size() << " only in A, "
              << report["only_in_b"].size() << " only in B\n";
    print_list(report["only_in_a"], "only in A:");
    print_list(report["only_in_b"], "only in B:");
  }
  if (graphs) {
    const auto& g = report["edges"];
    auto side = [&](const char* name, const std::string& file, bool from_faces) {
      return std::string(name) + " " + file + ": " + std::to_string(g[name[0] == 'A' ? "a" : "b"].get<std::size_t>()) +
             (from_faces ? " edges of its faces" : " edges");
    };
    std::cout << side("A", o.a, g["a_from_faces"]) << "; " << side("B", o.b, g["b_from_faces"]) << "; "
              << g["common"] << " common, " << g["only_in_a"].size() << " only in A, " << g["only_in_b"].size()
              << " only in B\n";
    print_list(g["only_in_a"], "edges only in A:");
    print_list(g["only_in_b"], "edges only in B:");
  }
  return equal ? 0 : 1;
}

}  // namespace

Runner add_diff_command(CLI::App& app) {
  auto* sub = app.add_subcommand("diff", "Compare two reconstructions of the same points: faces, and edges of stage graphs");
  sub->footer("Exit status: 0 the same faces (and edges), 1 different, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg diff mesh.ply other.off --points points.xyz --trace trace.jsonl");
  auto o = std::make_shared<DiffOptions>();
  sub->add_option("a", o->a, "First mesh or stage graph (.off, .ply, .obj)")->required();
  sub->add_option("b", o->b, "Second mesh or stage graph")->required();
  sub->add_option("--points", o->points, "The input points; face indices refer to them (default: A's vertices)");
  sub->add_option("--trace", o->trace, "The trace of sdg's run: why sdg lacks a face the other mesh has");
  sub->add_flag("--json", o->json, "Write the comparison as JSON");
  return [o] { return run_diff(*o); };
}

}  // namespace sdg::cli
