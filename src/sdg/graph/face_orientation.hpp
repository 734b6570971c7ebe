// A consistent orientation of a set of triangles (docs/spec/step7.md,
// "Orientation"): the faces are joined through their shared edges; a
// breadth-first search (Boost.Graph) over each component, from its smallest
// face id as given, turns the neighbour across an edge with exactly two faces
// so that it runs the edge the other way. A face reached across an edge with
// more than two faces keeps the corner order it has. A component is
// non-orientable (Möbius strip) when, after the search, an edge with two
// faces is run the same way by both: a fold.
//
// The search examines a face's edges in the order of its corners after it is
// turned, and the faces at an edge in increasing id; on a non-orientable
// component that order decides where the folds lie (the mesh sdg writes).
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/core/face.hpp"

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace sdg {

// The faces at each edge, in increasing face id.
using FacesAtEdges = std::unordered_map<EdgeKey, std::vector<std::size_t>, EdgeKeyHash>;
FacesAtEdges faces_at_edges(const std::vector<Face>& faces);

struct FaceOrientation {
  std::vector<Face> oriented;                 // the faces in their order, turned (corners 0 and 1 swapped) or not
  std::vector<std::size_t> component_of_face;  // components joined through shared edges, numbered by smallest face
  std::size_t components = 0;
  std::vector<bool> orientable;  // per component: no fold
  std::vector<EdgeKey> folds;    // the edges with two faces that run them the same way, sorted
};

// `at_edge` must be faces_at_edges(faces).
FaceOrientation orient_faces(const std::vector<Face>& faces, const FacesAtEdges& at_edge);

}  // namespace sdg
