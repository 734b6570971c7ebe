#include "cli/stage_files.hpp"

#include "sdg/io/input_error.hpp"

#include <sstream>

namespace sdg::cli {
namespace {

long index_of(const std::string& text, const std::string& line) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw InputError("not an index '" + text + "' in line '" + line + "'");
  return v;
}

}  // namespace

std::map<IndexEdge, std::string> parse_stage_edges(const std::string& bytes, bool one_based) {
  std::map<IndexEdge, std::string> out;
  std::string group;
  std::istringstream lines(bytes);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string head;
    if (!(in >> head) || head[0] == '#' || head == "v") continue;
    if (head == "g") {
      in >> group;
      continue;
    }
    std::string a, b;
    if (head == "l")
      in >> a >> b;
    else
      a = head, in >> b;
    IndexEdge e{index_of(a, line), index_of(b, line)};
    if (one_based) --e.first, --e.second;
    out[e] = group;
  }
  return out;
}

std::vector<std::vector<long>> parse_mesh_faces(const std::string& bytes, bool one_based) {
  std::vector<std::vector<long>> out;
  std::istringstream lines(bytes);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string head;
    if (!(in >> head) || head[0] == '#' || head == "v") continue;
    std::vector<long> face;
    if (head != "f") face.push_back(index_of(head, line));
    for (std::string v; in >> v;) face.push_back(index_of(v.substr(0, v.find('/')), line));  // "f 1/1 2/2 3/3"
    if (one_based)
      for (long& v : face) --v;
    out.push_back(face);
  }
  return out;
}

}  // namespace sdg::cli
