// The certificate the checker issues for a triangle mesh, and the
// options that choose what is checked. Schema: docs/spec/certificate.md.
#pragma once

#include "exact_vector.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sdg::verify {

// The thresholds, exact rational degrees, with the paper's names and defaults.
struct Bounds {
  Rational facepair_anglemin{60};       // Rule 12: interior dihedral angle at an interior edge
  Rational thin_triangle_anglemin{10};  // Rule 2's angle: smallest angle of a triangle
  Rational overlay_anglemin{45};        // Rule 11 (with --points): face over an input point
};

// Sets one bound from "name=value" (value: exact decimal degrees). Throws
// std::invalid_argument for an unknown name, a non-number or a value out of range.
void set_bound(Bounds& bounds, const std::string& assignment);

struct CheckOptions {
  Bounds bounds;
  bool brute_force = false;        // O(F²) Rule 10 and O(F·P) Rule 11, for tests
  bool allow_forced_thin = false;  // thin triangles forced by a close pair do not invalidate
  std::size_t max_witnesses = 20;  // witnesses kept per check (count is always complete)
};

// One failed check: how often, and the first witnesses in a canonical order.
// A witness is a JSON object naming faces / edges / vertices / points by their
// 0-based index in the input file.
struct Violation {
  Violation() = default;
  explicit Violation(std::string name) : check(std::move(name)) {}
  std::string check;
  std::size_t count = 0;
  std::vector<nlohmann::json> witnesses;
};

// The mesh counts (definitions: docs/spec/mesh_counts.md).
struct ComponentTopology {
  std::size_t faces = 0, edges = 0, vertices = 0;
  std::size_t boundary_loops = 0;       // of the split mesh
  std::size_t bow_tie_vertices = 0;     // its vertices that have more than one fan
  long euler_characteristic = 0;        // V − E + F
  long split_euler_characteristic = 0;  // V′ − E + F, V′ its fans
  bool manifold = true;       // no edge with > 2 faces, no vertex with > 1 fan
  bool closed = false;        // manifold and no boundary edge
  bool orientable = true;     // faces can be oriented consistently across 2-face edges
  bool oriented = true;       // ... and already are, as given
  std::optional<long> genus;  // orientable, no edge with > 2 faces: (2 − χ′ − b)/2
};

// A boundary loop of the split mesh: its vertex sequence (a cycle, first vertex
// not repeated), or, for a piece that is no cycle (at a fin), its sorted vertices.
struct BoundaryLoop {
  std::size_t component = 0;
  std::vector<std::size_t> vertices;
  bool cycle = true;
};

// A vertex with more than one fan; each fan as its faces (file indices, ascending).
struct BowTie {
  std::size_t vertex = 0;
  std::vector<std::vector<std::size_t>> fans;
};

struct Topology {
  std::vector<ComponentTopology> components;  // ordered by their smallest face index
  std::size_t boundary_loops = 0;
  std::size_t bow_tie_vertices = 0;
  std::size_t unused_points = 0;  // of the input points (with --points), else of the mesh's vertex list
  long euler_characteristic = 0;
  std::vector<BoundaryLoop> loops;  // in the order of their start (vertex, fan)
  std::vector<BowTie> bow_ties;     // by vertex
};

struct Interpolation {
  bool checked = false;              // --points given
  std::size_t input_points_read = 0; // lines/records of the points file
  std::size_t input_points = 0;      // distinct input points
  std::size_t used_points = 0;       // distinct input points that are vertices of some face
  std::size_t extra_vertices = 0;    // distinct face-vertex positions that are no input point
  std::size_t unreferenced_vertices = 0;  // mesh vertices used by no face (not a violation)
};

struct Certificate {
  bool valid = true;
  std::vector<Violation> violations;  // only checks that failed, in a fixed order
  std::vector<Violation> allowed;     // findings that do not invalidate (thin_triangle_forced with allow_forced_thin)
  bool allow_forced_thin = false;
  Topology topology;
  Interpolation interpolation;
  std::size_t mesh_vertices = 0, mesh_faces = 0;
  std::string input_sha256, mesh_sha256;  // empty when unknown
  Bounds bounds;
  bool brute_force = false;
  std::optional<nlohmann::json> smallest_dihedral;  // the smallest interior dihedral angle found
};

nlohmann::json to_json(const Certificate& certificate);
// The human-readable summary printed when no --json file is asked for.
std::string summary(const Certificate& certificate);

// The violation named `check`, or nullptr.
const Violation* find_violation(const Certificate& certificate, const std::string& check);

}  // namespace sdg::verify
