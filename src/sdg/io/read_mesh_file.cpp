// Dispatch on the format (given, from the extension, or from the first bytes),
// and whole-file reading with clear errors.
#include "sdg/io/file_extension.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/stat.h>

namespace sdg {
namespace {

// A stream without a name to go by: standard input, a pipe, a character device.
bool is_stream(const std::string& path) {
  if (path == "-" || path == "/dev/stdin") return true;
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode));
}

std::string sniff_format(const std::string& bytes) {
  if (bytes.rfind("ply", 0) == 0) return "ply";
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  if (bytes.compare(i, 3, "OFF") == 0) return "off";
  for (std::size_t line = 0; line < bytes.size(); line = bytes.find('\n', line) + 1) {
    if (bytes.compare(line, 2, "v ") == 0) return "obj";
    if (bytes.find('\n', line) == std::string::npos) break;
  }
  return "xyz";
}

}  // namespace

bool is_input_format(const std::string& format) {
  return format == "xyz" || format == "pwn" || format == "ply" || format == "off" || format == "obj";
}

std::string input_name(const std::string& path) { return path == "-" ? "stdin" : path; }

std::string read_file_bytes(const std::string& path) {
  const std::string name = input_name(path);
  std::ostringstream buffer;
  if (path == "-") {
    buffer << std::cin.rdbuf();
    if (std::cin.bad()) throw InputError(name + ": read error");
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(name + ": cannot open: " + std::strerror(errno));
    buffer << in.rdbuf();
    if (in.bad()) throw InputError(name + ": read error");
  }
  std::string bytes = std::move(buffer).str();
  if (bytes.empty()) throw InputError(name + ": empty " + (is_stream(path) ? "input" : "file"));
  return bytes;
}

RawMesh read_mesh_file(const std::string& path, const std::string& format) {
  const std::string name = input_name(path);
  std::string kind = lower_case(format);
  if (!kind.empty() && !is_input_format(kind))
    throw InputError("unknown input format '" + format + "' (expected xyz, pwn, ply, off or obj)");
  if (kind.empty()) kind = file_extension(path);
  const bool sniff = !is_input_format(kind) && is_stream(path);
  if (!is_input_format(kind) && !sniff)
    throw InputError(name + ": unknown file type" + (kind.empty() ? " (no extension" : " (." + kind) +
                     "; expected .xyz, .pwn, .ply, .off or .obj, or give --format)");
  const std::string bytes = read_file_bytes(path);
  if (sniff) kind = sniff_format(bytes);
  if (kind == "xyz" || kind == "pwn") return read_xyz(name, bytes);
  if (kind == "ply") return read_ply(name, bytes);
  if (kind == "off") return read_off(name, bytes);
  return read_obj(name, bytes);
}

}  // namespace sdg
