#include "sdg/graph/face_orientation.hpp"

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/pending/queue.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace sdg {
namespace {

// True when f runs from u to v (u directly followed by v, cyclically).
bool runs(const Face& f, std::size_t u, std::size_t v) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == u && f[(k + 1) % 3] == v) return true;
  return false;
}

Face turned(Face f) {
  std::swap(f[0], f[1]);
  return f;
}

// The search runs on the orientation double cover: vertex 2·f + s is face f
// as given (s = 0) or turned (s = 1). Its out-edges follow the edges of that
// oriented face in corner order, the faces at each edge in increasing id: to
// the neighbour in the orientation that runs a two-face edge the other way,
// across an edge with more faces to the neighbour as given. Both vertices of
// a face share one colour, so the search reaches each face once, in the
// orientation of the first edge that reaches it.
using Cover = boost::compressed_sparse_row_graph<boost::directedS>;

Cover orientation_cover(const std::vector<Face>& faces, const FacesAtEdges& at_edge) {
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(12 * faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& c = faces[f];
    // Edge k runs c[k] -> c[k + 1] in f as given; turned (c[1], c[0], c[2]),
    // f runs its edges 0, 2, 1, each the other way.
    std::array<const std::vector<std::size_t>*, 3> at;
    for (int k = 0; k < 3; ++k) at[std::size_t(k)] = &at_edge.at(edge_key(c[k], c[(k + 1) % 3]));
    for (int s = 0; s < 2; ++s)
      for (int k : s ? std::array{0, 2, 1} : std::array{0, 1, 2}) {
        const std::size_t u = s ? c[(k + 1) % 3] : c[k], v = s ? c[k] : c[(k + 1) % 3];
        const std::vector<std::size_t>& ids = *at[std::size_t(k)];
        for (std::size_t g : ids) {
          if (g == f) continue;
          const bool turn = ids.size() == 2 && runs(faces[g], u, v);
          edges.emplace_back(2 * f + std::size_t(s), 2 * g + (turn ? 1 : 0));
        }
      }
  }
  return Cover(boost::edges_are_sorted, edges.begin(), edges.end(), 2 * faces.size());
}

struct Discover : boost::default_bfs_visitor {
  FaceOrientation* out;
  const std::vector<Face>* faces;
  void discover_vertex(std::size_t v, const Cover&) const {
    const std::size_t f = v / 2;
    if (v % 2) out->oriented[f] = turned((*faces)[f]);
    out->component_of_face[f] = out->components - 1;
  }
};

}  // namespace

FacesAtEdges faces_at_edges(const std::vector<Face>& faces) {
  FacesAtEdges at_edge;
  at_edge.reserve(2 * faces.size());
  for (std::size_t id = 0; id < faces.size(); ++id)
    for (int k = 0; k < 3; ++k) at_edge[edge_key(faces[id][k], faces[id][(k + 1) % 3])].push_back(id);
  return at_edge;
}

FaceOrientation orient_faces(const std::vector<Face>& faces, const FacesAtEdges& at_edge) {
  FaceOrientation out;
  out.oriented = faces;
  out.component_of_face.assign(faces.size(), 0);
  const Cover cover = orientation_cover(faces, at_edge);
  std::vector<boost::default_color_type> colour(faces.size(), boost::white_color);
  const auto face_of = boost::make_function_property_map<std::size_t>([](std::size_t v) { return v / 2; });
  const auto colour_map = boost::make_iterator_property_map(colour.begin(), face_of);
  boost::queue<std::size_t> queue;
  Discover visitor;
  visitor.out = &out;
  visitor.faces = &faces;
  for (std::size_t start = 0; start < faces.size(); ++start) {
    if (colour[start] != boost::white_color) continue;
    ++out.components;
    boost::breadth_first_visit(cover, 2 * start, queue, visitor, colour_map);
  }
  out.orientable.assign(out.components, true);
  for (const auto& [e, ids] : at_edge) {
    if (ids.size() != 2) continue;
    if (runs(out.oriented[ids[0]], e.first, e.second) == runs(out.oriented[ids[1]], e.first, e.second)) {
      out.folds.push_back(e);
      out.orientable[out.component_of_face[ids[0]]] = false;
    }
  }
  std::sort(out.folds.begin(), out.folds.end());
  return out;
}

}  // namespace sdg
