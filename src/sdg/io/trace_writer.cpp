#include "sdg/io/trace_writer.hpp"

#include "sdg/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

namespace sdg {

void write_trace(const std::string& path, const Trace& trace, const PointSet& points, bool with_values) {
  auto to_input = [&](const std::vector<std::size_t>& canonical) {
    std::vector<std::size_t> out;
    for (std::size_t c : canonical) out.push_back(points.input_index.at(c));
    return out;
  };
  write_file_atomically(path, [&](std::ostream& out) {
    for (const Decision& d : trace.decisions()) {
      nlohmann::json j;
      j["step"] = d.step;
      j["rule"] = d.rule;
      j["candidate"] = to_input(d.candidate);
      j["verdict"] = d.accepted ? "accepted" : "rejected";
      if (d.witness_kind != WitnessKind::kNone) {
        j["witness_kind"] = witness_kind_name(d.witness_kind);
        j["witness"] = to_input(d.witness);
      }
      if (!d.note.empty()) j["note"] = d.note;
      for (const auto& [x, y] : d.def5_excluded) j["def5_excluded"].push_back(to_input({x, y}));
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
