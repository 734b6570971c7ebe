// Reconstructs a regular tetrahedron through the public interface and checks
// the closed mesh: exit 0 when it has four faces, one object and no boundary.
#include <sdg/sdg.hpp>

#include <iostream>

int main() {
  const std::vector<sdg::Point3> points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const sdg::Result result = sdg::reconstruct(points);
  for (const sdg::Face& f : result.mesh) std::cout << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
  const bool ok = result.mesh.size() == 4 && result.report.objects == 1 && result.report.boundary_loops == 0;
  std::cout << (ok ? "ok" : "unexpected mesh") << '\n';
  return ok ? 0 : 1;
}
