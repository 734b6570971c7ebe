#include "sdg/io/writers.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/file_extension.hpp"
#include "sdg/io/decimal.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <iostream>
#include <map>
#include <stdexcept>

namespace sdg {
namespace {

std::string output_format(const std::string& path, const std::string& format, const std::string& what,
                          const std::vector<std::string>& allowed) {
  const std::string kind = format.empty() ? file_extension(path) : lower_case(format);
  if (std::find(allowed.begin(), allowed.end(), kind) != allowed.end()) return kind;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "." : ", .") + a;
  if (!format.empty()) throw std::invalid_argument("--output-format " + format + ": " + what + " is written as " + list);
  if (path == "-") throw std::invalid_argument("-o -: give --output-format (" + what + ": " + list + ")");
  if (kind.empty())
    throw std::invalid_argument(path + ": no file extension; " + what + " is written as " + list +
                                " (or give --output-format)");
  throw std::invalid_argument(path + ": " + what + " is written as " + list + ", not ." + kind);
}

// Standard output for "-", else an atomic file.
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path != "-") return write_file_atomically(path, write);
  write(std::cout);
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("standard output: write failed");
}

void write_stl(std::ostream& out, const PointSet& points, const std::vector<Face>& faces) {
  auto corner = [&](std::size_t canonical, double xyz[3]) {
    const Point3& p = points.points[canonical];
    xyz[0] = p.x.get_d(), xyz[1] = p.y.get_d(), xyz[2] = p.z.get_d();
  };
  auto number = [](double v) {  // the shortest text that reads back as v
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
  };
  out << "solid sdg\n";
  for (const Face& f : faces) {
    double a[3], b[3], c[3];
    corner(f[0], a), corner(f[1], b), corner(f[2], c);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) x = length > 0 ? x / length : 0;
    out << "  facet normal " << number(n[0]) << ' ' << number(n[1]) << ' ' << number(n[2]) << "\n    outer loop\n";
    for (const double* p : {a, b, c})
      out << "      vertex " << number(p[0]) << ' ' << number(p[1]) << ' ' << number(p[2]) << '\n';
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid sdg\n";
}

void write_vertex_coordinates(std::ostream& out, const Point3& p) {
  out << to_decimal(p.x) << ' ' << to_decimal(p.y) << ' ' << to_decimal(p.z) << '\n';
}

const Point3& input_point(const PointSet& points, std::size_t input_index) {
  return points.points[points.canonical_of_input[input_index]];
}

void write_ply_vertex_header(std::ostream& out, const PointSet& points) {
  out << "ply\nformat ascii 1.0\ncomment written by sdg; exact decimal coordinates\n"
      << "element vertex " << points.input_size() << "\n"
      << "property double x\nproperty double y\nproperty double z\n";
}

}  // namespace

std::string edge_group(const EdgeInfo& info) {
  if ((info.features & kRing) && (info.features & kPath)) return "ring_path";
  if (info.features & kRing) return "ring";
  if (info.features & kPath) return "path";
  return "step" + std::to_string(info.step);
}

std::string graph_output_format(const std::string& path, const std::string& format) {
  return output_format(path, format, "a graph stage", {"obj", "ply"});
}

std::string mesh_output_format(const std::string& path, const std::string& format) {
  return output_format(path, format, "a mesh", {"off", "ply", "obj", "stl"});
}

void write_graph(const std::string& path, const PointSet& points, const Sdg& graph, const std::string& format) {
  const std::string ext = graph_output_format(path, format);
  const auto edges = graph.edges();
  write_output(path, [&](std::ostream& out) {
    if (ext == "ply") {
      write_ply_vertex_header(out, points);
      out << "element edge " << edges.size() << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const auto& [a, b] : edges) out << points.input_index[a] << ' ' << points.input_index[b] << '\n';
      return;
    }
    out << "# sdg stage graph: " << points.input_size() << " vertices (input order), " << edges.size() << " edges\n";
    for (std::size_t i = 0; i < points.input_size(); ++i) {
      out << "v ";
      write_vertex_coordinates(out, input_point(points, i));
    }
    // Each group lists its edges by input indices, smaller first, in increasing order.
    std::map<std::string, std::vector<EdgeKey>> groups;
    for (const auto& e : edges)
      groups[edge_group(graph.info(e.first, e.second))].push_back(
          edge_key(points.input_index[e.first], points.input_index[e.second]));
    for (auto& [name, group] : groups) {
      std::sort(group.begin(), group.end());
      out << "g " << name << '\n';
      for (const auto& [a, b] : group) out << "l " << a + 1 << ' ' << b + 1 << '\n';
    }
  });
}

void write_mesh(const std::string& path, const PointSet& points, const std::vector<Face>& faces,
                const std::string& format) {
  const std::string ext = mesh_output_format(path, format);
  auto corner = [&](std::size_t canonical) { return points.input_index[canonical]; };
  write_output(path, [&](std::ostream& out) {
    if (ext == "stl") {
      write_stl(out, points, faces);
    } else if (ext == "off") {
      out << "OFF\n" << points.input_size() << ' ' << faces.size() << " 0\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const Face& f : faces) out << "3 " << corner(f[0]) << ' ' << corner(f[1]) << ' ' << corner(f[2]) << '\n';
    } else if (ext == "ply") {
      write_ply_vertex_header(out, points);
      out << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
      for (std::size_t i = 0; i < points.input_size(); ++i) write_vertex_coordinates(out, input_point(points, i));
      for (const Face& f : faces) out << "3 " << corner(f[0]) << ' ' << corner(f[1]) << ' ' << corner(f[2]) << '\n';
    } else {
      for (std::size_t i = 0; i < points.input_size(); ++i) {
        out << "v ";
        write_vertex_coordinates(out, input_point(points, i));
      }
      for (const Face& f : faces)
        out << "f " << corner(f[0]) + 1 << ' ' << corner(f[1]) + 1 << ' ' << corner(f[2]) + 1 << '\n';
    }
  });
}

}  // namespace sdg
