// Dispatch on the file extension, and whole-file reading with clear errors.
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sdg {

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  std::string bytes = std::move(buffer).str();
  if (bytes.empty()) throw InputError(path + ": empty file");
  return bytes;
}

RawMesh read_mesh_file(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != "xyz" && ext != "ply" && ext != "off" && ext != "obj")
    throw InputError(path + ": unknown file type (expected .xyz, .ply, .off or .obj)");
  const std::string bytes = read_file_bytes(path);
  if (ext == "xyz") return read_xyz(path, bytes);
  if (ext == "ply") return read_ply(path, bytes);
  if (ext == "off") return read_off(path, bytes);
  return read_obj(path, bytes);
}

}  // namespace sdg
