// The set FT of reconstructed triangles of Step 7 (Mencl & Müller, Operation 3),
// with the incidences the rules read: the faces at an edge (Rules 9, 12) and
// the faces at a point (Definition 5). A face is stored as its canonical
// (sorted) index triple; face ids are the order of insertion.
#pragma once

#include "sdg/core/edge_face_table.hpp"
#include "sdg/core/edge_key.hpp"
#include "sdg/core/face.hpp"

#include <algorithm>
#include <vector>

namespace sdg {

class FaceSet {
 public:
  explicit FaceSet(std::size_t vertex_count) : at_vertex_(vertex_count) {}

  bool contains(const Face& f) const {
    const auto& here = at_vertex_[f[0]];  // a few faces per point
    return std::any_of(here.begin(), here.end(), [&](std::size_t id) { return faces_[id] == f; });
  }
  // Adds a canonical face that is not yet there; returns its id.
  std::size_t add(const Face& f) {
    const std::size_t id = faces_.size();
    faces_.push_back(f);
    for (int k = 0; k < 3; ++k) {
      at_edge_.add(f[k], f[(k + 1) % 3], id);
      at_vertex_[f[k]].push_back(id);
    }
    return id;
  }
  // Room for `edges` edges with faces, and `faces` faces, without growing.
  void reserve(std::size_t edges, std::size_t faces) {
    at_edge_.reserve(edges);
    faces_.reserve(faces);
  }
  // The faces in order of insertion, moved out of a set that is used no more.
  std::vector<Face> take_faces() && { return std::move(faces_); }
  // Removes the face added last (undoing add()).
  void pop_back() {
    const Face f = faces_.back();
    for (int k = 0; k < 3; ++k) {
      at_edge_.remove_last(f[k], f[(k + 1) % 3]);
      at_vertex_[f[k]].pop_back();
    }
    faces_.pop_back();
  }
  const std::vector<Face>& faces() const { return faces_; }
  std::size_t size() const { return faces_.size(); }
  // Face ids at the edge ab, in increasing id (valid until the next add or pop_back).
  FaceIdRange at_edge(std::size_t a, std::size_t b) const { return at_edge_.ids(a, b); }
  // Face ids at the point v, in increasing id.
  const std::vector<std::size_t>& at_vertex(std::size_t v) const { return at_vertex_[v]; }

 private:
  std::vector<Face> faces_;
  EdgeFaceTable at_edge_;
  std::vector<std::vector<std::size_t>> at_vertex_;
};

}  // namespace sdg
