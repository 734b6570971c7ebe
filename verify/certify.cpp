// Runs the checks in the certificate's fixed order (docs/spec/certificate.md).
#include "certify.hpp"

#include "checks.hpp"
#include "triangle_mesh.hpp"

#include <chrono>

namespace sdg::verify {
namespace {

// Reports each finished phase with its time.
class PhaseClock {
 public:
  explicit PhaseClock(const CheckProgress& progress) : progress_(progress) {}
  void done(std::size_t phase) {
    const auto now = std::chrono::steady_clock::now();
    if (progress_) progress_(phase, std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }

 private:
  const CheckProgress& progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

const std::vector<std::string>& certify_phases() {
  static const std::vector<std::string> phases = {
      "reading",         "mesh", "coincident vertices", "manifold",      "intersections",
      "dihedral angles", "thin triangles", "overlaying faces", "interpolation", "topology"};
  return phases;
}

Certificate certify(const RawMesh& mesh, const std::vector<Point3>* points, const CheckOptions& options,
                    const CheckProgress& progress) {
  PhaseClock clock(progress);
  Certificate c;
  c.bounds = options.bounds;
  c.brute_force = options.brute_force;
  c.allow_forced_thin = options.allow_forced_thin;
  c.mesh_vertices = mesh.vertices.size();
  c.mesh_faces = mesh.faces.size();
  const TriangleMesh m = build_triangle_mesh(mesh, options, c.violations);
  clock.done(1);
  check_coincident_vertices(m, options, c.violations);
  clock.done(2);
  check_manifold(m, options, c.violations);
  clock.done(3);
  check_intersections(m, options, c.violations);
  clock.done(4);
  c.smallest_dihedral = check_dihedral_angles(m, options, c.violations);
  clock.done(5);
  std::vector<ExactPoint> input;
  if (points) input = to_exact_points(*points);
  // The point set: the input points, or else the mesh's own vertices.
  check_thin_triangles(m, points ? input : m.vertices, options, c.violations, c.allowed);
  clock.done(6);
  if (points) check_overlaying_faces(m, input, options, c.violations);
  clock.done(7);
  if (points) c.interpolation = check_interpolation(m, input, options, c.violations);
  clock.done(8);
  c.topology = compute_topology(m);
  c.topology.unused_points = points ? c.interpolation.input_points - c.interpolation.used_points
                                    : count_unused_points(m);
  clock.done(9);
  c.valid = c.violations.empty();
  return c;
}

Certificate certify_files(const std::string& mesh_path, const std::optional<std::string>& points_path,
                          const CheckOptions& options, const CheckProgress& progress) {
  PhaseClock clock(progress);
  const std::string mesh_bytes = read_file_bytes(mesh_path);
  const RawMesh mesh = read_mesh_file(mesh_path);
  std::optional<RawMesh> points;
  std::string points_sha;
  if (points_path) {
    points_sha = sha256_hex(read_file_bytes(*points_path));
    points = read_mesh_file(*points_path);
  }
  clock.done(0);
  Certificate c = certify(mesh, points ? &points->vertices : nullptr, options, progress);
  c.mesh_sha256 = sha256_hex(mesh_bytes);
  c.input_sha256 = points_sha;
  return c;
}

}  // namespace sdg::verify
