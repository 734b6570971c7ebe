// The checker's entry points: certify a mesh already read, or a mesh file
// (with an optional points file), as `sdg verify` does.
#pragma once

#include "certificate.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sdg::verify {

// Runs every check; interpolation and Rule 11 only when `points` is given.
Certificate certify(const RawMesh& mesh, const std::vector<Point3>* points, const CheckOptions& options);

// Reads the files with the sdg readers (throws sdg::InputError when unreadable)
// and records their SHA-256.
Certificate certify_files(const std::string& mesh_path, const std::optional<std::string>& points_path,
                          const CheckOptions& options);

// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(const std::string& bytes);

}  // namespace sdg::verify
