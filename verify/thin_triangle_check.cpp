// Thin triangles (the angle of Rule 2, thin_triangle_anglemin, applied to the
// faces): a face with an angle below the bound at some corner. Exact, with an
// interval filter in front.
#include "angle_threshold.hpp"
#include "checks.hpp"

namespace sdg::verify {

void check_thin_triangles(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  const AngleThreshold threshold(options.bounds.thin_triangle_anglemin);
  Violation v{"thin_triangle"};
  for (const Triangle& t : m.triangles)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = t.v[k], b = t.v[(k + 1) % 3], c = t.v[(k + 2) % 3];
      const std::optional<int> filtered =
          threshold.compare(m.enclosure(b) - m.enclosure(a), m.enclosure(c) - m.enclosure(a));
      if (filtered && *filtered >= 0) continue;
      const ExactVector ab = m.point(b) - m.point(a), ac = m.point(c) - m.point(a);
      if (threshold.compare(ab, ac) < 0) {
        add_witness(v, {{"face", t.face}, {"vertex", t.v[k]}, {"degrees_approx", approximate_degrees(ab, ac)}},
                    options);
        break;  // one witness per face
      }
    }
  if (v.count) out.push_back(std::move(v));
}

}  // namespace sdg::verify
