#include "cli/graph_edges.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace sdg::cli {
namespace {

std::string extension(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::array<std::size_t, 2> checked(long long a, long long b, std::size_t vertices, const std::string& where) {
  if (a < 0 || b < 0 || std::size_t(a) >= vertices || std::size_t(b) >= vertices || a == b)
    throw InputError(where + ": bad edge " + std::to_string(a) + " " + std::to_string(b));
  return {std::size_t(std::min(a, b)), std::size_t(std::max(a, b))};
}

std::vector<GraphLine> obj_lines(const std::string& path, const std::string& bytes, std::size_t vertices) {
  std::istringstream in(bytes);
  std::vector<GraphLine> out;
  std::string line, group;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "g") {
      words >> group;
    } else if (tag == "l") {
      std::vector<long long> v;
      std::string corner;
      while (words >> corner) {
        try {
          v.push_back(std::stoll(corner.substr(0, corner.find('/'))));
        } catch (const std::exception&) {
          throw InputError(path + ":" + std::to_string(number) + ": bad 'l' line");
        }
      }
      if (v.size() < 2) throw InputError(path + ":" + std::to_string(number) + ": an 'l' line with one vertex");
      for (std::size_t i = 0; i + 1 < v.size(); ++i)
        out.push_back({group, checked(v[i] - 1, v[i + 1] - 1, vertices, path + ":" + std::to_string(number))});
    }
  }
  return out;
}

std::vector<GraphLine> ply_lines(const std::string& path, const std::string& bytes, std::size_t vertices) {
  std::istringstream in(bytes);
  std::string line;
  std::vector<std::pair<std::string, std::size_t>> elements;  // name, count
  std::vector<std::vector<std::string>> properties;
  bool ascii = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "format") {
      std::string format;
      words >> format;
      ascii = format == "ascii";
    } else if (tag == "element") {
      std::string name;
      std::size_t count = 0;
      words >> name >> count;
      elements.push_back({name, count});
      properties.emplace_back();
    } else if (tag == "property" && !properties.empty()) {
      std::string word, last;
      while (words >> word) last = word;
      properties.back().push_back(last);
    } else if (tag == "end_header") {
      break;
    }
  }
  const bool has_edges =
      std::any_of(elements.begin(), elements.end(), [](const auto& e) { return e.first == "edge" && e.second > 0; });
  if (!has_edges) return {};
  if (!ascii) throw InputError(path + ": edges of a binary .ply are not read (write the stage as .obj or ascii .ply)");
  std::vector<GraphLine> out;
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const auto& props = properties[k];
    const auto first = std::find(props.begin(), props.end(), "vertex1"), second = std::find(props.begin(), props.end(), "vertex2");
    for (std::size_t row = 0; row < elements[k].second; ++row) {
      if (!std::getline(in, line)) throw InputError(path + ": the file ends inside element " + elements[k].first);
      if (elements[k].first != "edge") continue;
      if (first == props.end() || second == props.end()) throw InputError(path + ": edge element without vertex1, vertex2");
      std::istringstream words(line);
      std::vector<long long> values;
      long long v = 0;
      while (words >> v) values.push_back(v);
      const std::size_t i = std::size_t(first - props.begin()), j = std::size_t(second - props.begin());
      if (values.size() <= std::max(i, j)) throw InputError(path + ": short edge row " + std::to_string(row));
      out.push_back({"", checked(values[i], values[j], vertices, path + ": edge row " + std::to_string(row))});
    }
  }
  return out;
}

}  // namespace

std::vector<GraphLine> read_graph_lines(const std::string& path, std::size_t vertices) {
  const std::string ext = extension(path);
  if (ext == "obj") return obj_lines(path, read_file_bytes(path), vertices);
  if (ext == "ply") return ply_lines(path, read_file_bytes(path), vertices);
  return {};
}

}  // namespace sdg::cli
