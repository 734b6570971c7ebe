// What a reader returns: vertices in file order (exact), and faces as vertex
// index lists (empty for point formats). Readers check syntax and index
// ranges; what the faces mean is for the checker (verify/) to judge.
#pragma once

#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sdg {

struct RawMesh {
  std::vector<Point3> vertices;
  std::vector<std::vector<std::size_t>> faces;
  std::string ignored;  // what the reader read past, e.g. "columns 4..6", "vertex properties nx, ny, nz"; or empty
};

// The formats read_mesh_file knows: "xyz", "pwn" (CGAL's points with normals:
// x y z nx ny nz per line, read as .xyz), "ply", "off", "obj".
bool is_input_format(const std::string& format);

// Reads .xyz, .pwn, .ply (ascii, binary little/big endian), .off or .obj,
// chosen by `format` when given, else by the file name's extension
// (case-insensitive). "-" is standard input; standard input (also
// /dev/stdin) and pipes without a known extension are recognised by their
// first bytes ("ply", "OFF", a "v " line, else .xyz). Throws InputError.
RawMesh read_mesh_file(const std::string& path, const std::string& format = "");

// "stdin" for "-", else the path: the name errors show.
std::string input_name(const std::string& path);

// The per-format readers, for callers that know the format. `name` is used in
// error messages only; `bytes` is the whole file.
RawMesh read_xyz(const std::string& name, const std::string& bytes);
RawMesh read_ply(const std::string& name, const std::string& bytes);
RawMesh read_off(const std::string& name, const std::string& bytes);
RawMesh read_obj(const std::string& name, const std::string& bytes);

// The whole file as bytes ("-": standard input); throws InputError when it cannot be read.
std::string read_file_bytes(const std::string& path);

}  // namespace sdg
