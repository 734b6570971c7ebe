#include "sdg/graph/trace.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/point_set.hpp"

#include <nlohmann/json.hpp>

namespace sdg {

void Trace::write_json_lines(const std::string& path, const PointSet& points, bool with_values) const {
  auto to_input = [&](const std::vector<std::size_t>& canonical) {
    std::vector<std::size_t> out;
    for (std::size_t c : canonical) out.push_back(points.input_index.at(c));
    return out;
  };
  write_file_atomically(path, [&](std::ostream& out) {
    for (const Decision& d : decisions_) {
      nlohmann::json j;
      j["step"] = d.step;
      j["rule"] = d.rule;
      j["candidate"] = to_input(d.candidate);
      j["verdict"] = d.accepted ? "accepted" : "rejected";
      if (!d.witness_kind.empty()) {
        j["witness_kind"] = d.witness_kind;
        j["witness"] = to_input(d.witness);
      }
      if (!d.note.empty()) j["note"] = d.note;
      if (!d.profile.empty()) {
        j["trace_format"] = 2;
        j["profile"] = d.profile;
        j["readings"] = nlohmann::json::object();
        for (const auto& [name, value] : d.readings) j["readings"][name] = value;
      }
      if (with_values)
        for (const auto& [name, value] : d.values) j["values"][name] = value;
      out << j.dump() << '\n';
    }
  });
}

}  // namespace sdg
