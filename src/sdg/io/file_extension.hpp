// A file's format name from its path, shared by the readers (read_mesh_file)
// and the writers: the text after the last '.' of the file name, lower case
// ("" when there is none).
#pragma once

#include <cctype>
#include <string>

namespace sdg {

inline std::string lower_case(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string file_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower_case(path.substr(dot + 1));
}

}  // namespace sdg
