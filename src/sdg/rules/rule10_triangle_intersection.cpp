#include "sdg/rules/rule10_triangle_intersection.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

#include <stdexcept>

namespace sdg {

Verdict rule10_triangle_intersection_brute(const FaceSet& faces, const Face& candidate,
                                           const TriangleIntersection& test) {
  for (const Face& f : faces.faces())
    if (test.intersect(candidate, f)) return Verdict::rejected_by_face(f);
  return Verdict::accept();
}

Verdict rule10_triangle_intersection_indexed(const EnclosedPoints& points, const FaceSet& faces,
                                             const Face& candidate, const TriangleIntersection& test,
                                             const FaceBoxTree& index) {
  std::vector<std::size_t> near;
  index.query(triangle_box(points, candidate), near);
  for (std::size_t id : near) {
    if (id >= faces.size()) continue;  // a face removed again (the index keeps its box)
    const Face& f = faces.faces()[id];
    if (test.intersect(candidate, f)) return Verdict::rejected_by_face(f);
  }
  return Verdict::accept();
}

TriangleTest rule10_triangle_form(const StepInputs& inputs) {
  if (!inputs.intersection) throw std::logic_error("Rule 10 needs the step's triangle intersection test");
  const EnclosedPoints& points = inputs.context.enclosed();
  const TriangleIntersection* test = inputs.intersection;
  const FaceBoxTree* index = inputs.face_boxes;
  return [&points, test, index](const TriangleCandidate& t) {
    return index ? rule10_triangle_intersection_indexed(points, t.faces, t.face, *test, *index)
                 : rule10_triangle_intersection_brute(t.faces, t.face, *test);
  };
}

}  // namespace sdg
