// The checker's entry points: certify a mesh already read, or a mesh file
// (with an optional points file), as `sdg verify` does.
#pragma once

#include "certificate.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sdg::verify {

// The phases of a certification, in order, for a progress display: reading
// the files (certify_files only), then each check.
const std::vector<std::string>& certify_phases();
// Called when phase `index` of certify_phases() has finished, after `seconds`.
using CheckProgress = std::function<void(std::size_t index, double seconds)>;

// Runs every check; interpolation and Rule 11 only when `points` is given.
Certificate certify(const RawMesh& mesh, const std::vector<Point3>* points, const CheckOptions& options,
                    const CheckProgress& progress = {});

// Reads the files with the sdg readers (throws sdg::InputError when unreadable)
// and records their SHA-256.
Certificate certify_files(const std::string& mesh_path, const std::optional<std::string>& points_path,
                          const CheckOptions& options, const CheckProgress& progress = {});

// Lower-case hex SHA-256 of `bytes`.
std::string sha256_hex(const std::string& bytes);

}  // namespace sdg::verify
