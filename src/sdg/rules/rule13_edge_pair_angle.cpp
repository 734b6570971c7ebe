#include "sdg/rules/rule13_edge_pair_angle.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

namespace sdg {

Verdict rule13_edge_pair_angle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                               const AngleThreshold& edgepair_anglemax) {
  if (compare_angle_at(points[p], points[a], points[b], edgepair_anglemax) == CGAL::LARGER)
    return Verdict::reject();
  return Verdict::accept();
}

namespace {

bool is_border_edge(const FaceSet& faces, std::size_t p, std::size_t x) { return faces.at_edge(p, x).size() == 1; }

// pa, pb border edges: does the fan at p that holds pa's face end at pb?
bool same_fan(const FaceSet& faces, std::size_t p, std::size_t a, std::size_t b) {
  std::size_t face = faces.at_edge(p, a).front(), from = a;
  for (std::size_t step = 0; step < faces.at_vertex(p).size(); ++step) {
    const Face& f = faces.faces()[face];
    const std::size_t x = f[0] != p && f[0] != from ? f[0] : f[1] != p && f[1] != from ? f[1] : f[2];
    if (x == b) return true;
    const auto& across = faces.at_edge(p, x);
    if (across.size() != 2) return false;  // the fan's other border edge (or a fin) is not pb
    face = across[0] == face ? across[1] : across[0];
    from = x;
  }
  return false;
}

}  // namespace

Rule13Scope::Rule13Scope(const ReadingSet& readings)
    : kind_(readings.is("rule13_scope", "every_pair")     ? Kind::every_pair
            : readings.is("rule13_scope", "border_pairs") ? Kind::border_pairs
                                                           : Kind::fan_border_pairs) {}

bool Rule13Scope::judges(const FaceSet& faces, std::size_t p, std::size_t a, std::size_t b) const {
  if (kind_ == Kind::every_pair) return true;
  if (!is_border_edge(faces, p, a) || !is_border_edge(faces, p, b)) return false;
  return kind_ == Kind::border_pairs || same_fan(faces, p, a, b);
}

TriangleTest rule13_triangle_form(const StepInputs& inputs) {
  const std::vector<Point3>& points = inputs.context.points.points;
  return [&points, scope = Rule13Scope(inputs.readings),
          edgepair = AngleThreshold(inputs.context.params.edgepair_anglemax)](const TriangleCandidate& t) {
    if (!scope.judges(t.faces, t.p, t.a, t.b)) return Verdict::accept();
    return rule13_edge_pair_angle(points, t.p, t.a, t.b, edgepair);
  };
}

}  // namespace sdg
