// The certificate as JSON (schema: docs/spec/certificate.md) and as a
// human-readable summary; and the --bounds parser.
#include "certificate.hpp"

#include "sdg/io/decimal.hpp"

#include <sstream>
#include <stdexcept>

namespace sdg::verify {

void set_bound(Bounds& bounds, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--bounds expects name=value, got '" + assignment + "'");
  const std::string name = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  Rational* target = name == "facepair_anglemin"        ? &bounds.facepair_anglemin
                     : name == "thin_triangle_anglemin" ? &bounds.thin_triangle_anglemin
                     : name == "overlay_anglemin"       ? &bounds.overlay_anglemin
                                                        : nullptr;
  if (!target)
    throw std::invalid_argument("unknown bound '" + name +
                                "' (known: facepair_anglemin, thin_triangle_anglemin, overlay_anglemin)");
  const std::optional<Rational> value = parse_decimal(text);
  if (!value) throw std::invalid_argument("bound " + name + ": '" + text + "' is not a decimal number");
  if (*value < 0 || *value > 180) throw std::invalid_argument("bound " + name + " must lie in [0, 180] degrees");
  *target = *value;
}

const Violation* find_violation(const Certificate& c, const std::string& check) {
  for (const Violation& v : c.violations)
    if (v.check == check) return &v;
  return nullptr;
}

nlohmann::json to_json(const Certificate& c) {
  using nlohmann::json;
  auto list = [](const std::vector<Violation>& found) {
    json out = json::array();
    for (const Violation& v : found) out.push_back({{"check", v.check}, {"count", v.count}, {"witnesses", v.witnesses}});
    return out;
  };
  json components = json::array();
  for (const ComponentTopology& t : c.topology.components)
    components.push_back({{"faces", t.faces},
                          {"edges", t.edges},
                          {"vertices", t.vertices},
                          {"boundary_loops", t.boundary_loops},
                          {"bow_tie_vertices", t.bow_tie_vertices},
                          {"euler_characteristic", t.euler_characteristic},
                          {"split_euler_characteristic", t.split_euler_characteristic},
                          {"manifold", t.manifold},
                          {"closed", t.closed},
                          {"orientable", t.orientable},
                          {"oriented", t.oriented},
                          {"genus", t.genus ? json(*t.genus) : json(nullptr)}});
  json loops = json::array();
  for (const BoundaryLoop& l : c.topology.loops)
    loops.push_back({{"component", l.component}, {"vertices", l.vertices}, {"cycle", l.cycle}});
  json bow_ties = json::array();
  for (const BowTie& b : c.topology.bow_ties) bow_ties.push_back({{"vertex", b.vertex}, {"fans", b.fans}});
  json interpolation = nullptr;
  if (c.interpolation.checked)
    interpolation = {{"input_points_read", c.interpolation.input_points_read},
                     {"input_points", c.interpolation.input_points},
                     {"used_points", c.interpolation.used_points},
                     {"extra_vertices", c.interpolation.extra_vertices},
                     {"unreferenced_vertices", c.interpolation.unreferenced_vertices}};
  auto optional_text = [](const std::string& s) { return s.empty() ? json(nullptr) : json(s); };
  return {{"certificate_version", 1},
          {"valid", c.valid},
          {"violations", list(c.violations)},
          {"allowed", list(c.allowed)},
          {"allow_forced_thin", c.allow_forced_thin},
          {"topology",
           {{"components", c.topology.components.size()},
            {"boundary_loops", c.topology.boundary_loops},
            {"bow_tie_vertices", c.topology.bow_tie_vertices},
            {"unused_points", c.topology.unused_points},
            {"euler_characteristic", c.topology.euler_characteristic},
            {"per_component", components},
            {"loops", loops},
            {"bow_ties", bow_ties}}},
          {"interpolation", interpolation},
          {"mesh", {{"vertices", c.mesh_vertices}, {"faces", c.mesh_faces}}},
          {"smallest_dihedral", c.smallest_dihedral ? *c.smallest_dihedral : json(nullptr)},
          {"input_sha256", optional_text(c.input_sha256)},
          {"mesh_sha256", optional_text(c.mesh_sha256)},
          {"bounds",
           {{"facepair_anglemin", to_decimal(c.bounds.facepair_anglemin)},
            {"thin_triangle_anglemin", to_decimal(c.bounds.thin_triangle_anglemin)},
            {"overlay_anglemin", to_decimal(c.bounds.overlay_anglemin)}}},
          {"search", c.brute_force ? "brute" : "indexed"}};
}

std::string summary(const Certificate& c) {
  std::ostringstream s;
  s << (c.valid ? "VALID" : "INVALID") << ": " << c.mesh_faces << " faces, " << c.mesh_vertices << " vertices\n";
  for (const Violation& v : c.violations) {
    s << "  " << v.check << ": " << v.count;
    if (!v.witnesses.empty()) s << "  e.g. " << v.witnesses.front().dump();
    s << '\n';
  }
  for (const Violation& v : c.allowed) {
    s << "allowed (--allow-forced-thin) " << v.check << ": " << v.count;
    if (!v.witnesses.empty()) s << "  e.g. " << v.witnesses.front().dump();
    s << '\n';
  }
  s << "topology: " << c.topology.components.size() << " component(s), " << c.topology.boundary_loops
    << " boundary loop(s), euler characteristic " << c.topology.euler_characteristic << '\n';
  for (std::size_t i = 0; i < c.topology.components.size(); ++i) {
    const ComponentTopology& t = c.topology.components[i];
    s << "  component " << i << ": " << t.faces << " faces, chi " << t.euler_characteristic << ", "
      << t.boundary_loops << " boundary loop(s), " << (t.manifold ? "manifold" : "non-manifold") << ", "
      << (t.orientable ? "orientable" : "non-orientable");
    if (t.genus) s << ", genus " << *t.genus;
    s << '\n';
    if (i == 9 && c.topology.components.size() > 10) {
      s << "  ... " << c.topology.components.size() - 10 << " more\n";
      break;
    }
  }
  // Abridged lists (the JSON certificate has them complete), numbered as there.
  constexpr std::size_t kListed = 10, kVertices = 12;
  if (!c.topology.loops.empty()) s << "boundary loops (split at bow-tie vertices): " << c.topology.loops.size() << '\n';
  for (std::size_t i = 0; i < c.topology.loops.size() && i < kListed; ++i) {
    const BoundaryLoop& l = c.topology.loops[i];
    s << "  loop " << i << " (component " << l.component << ", " << l.vertices.size() << " vertices"
      << (l.cycle ? "" : ", not a cycle") << "):";
    for (std::size_t k = 0; k < l.vertices.size() && k < kVertices; ++k) s << ' ' << l.vertices[k];
    if (l.vertices.size() > kVertices) s << " ...";
    s << '\n';
  }
  if (c.topology.loops.size() > kListed) s << "  ... " << c.topology.loops.size() - kListed << " more loops\n";
  if (!c.topology.bow_ties.empty()) s << "bow-tie vertices: " << c.topology.bow_ties.size() << '\n';
  for (std::size_t i = 0; i < c.topology.bow_ties.size() && i < kListed; ++i) {
    const BowTie& b = c.topology.bow_ties[i];
    s << "  vertex " << b.vertex << ": " << b.fans.size() << " fans, faces";
    for (std::size_t k = 0; k < b.fans.size(); ++k) {
      s << (k ? " |" : "");
      for (std::size_t j = 0; j < b.fans[k].size() && j < kVertices; ++j) s << ' ' << b.fans[k][j];
      if (b.fans[k].size() > kVertices) s << " ...";
    }
    s << '\n';
  }
  if (c.topology.bow_ties.size() > kListed) s << "  ... " << c.topology.bow_ties.size() - kListed << " more bow-tie vertices\n";
  s << "unused points: " << c.topology.unused_points << '\n';
  if (c.interpolation.checked)
    s << "interpolation: " << c.interpolation.used_points << " of " << c.interpolation.input_points
      << " distinct input points used, " << c.interpolation.extra_vertices << " extra vertices, "
      << c.interpolation.unreferenced_vertices << " unreferenced vertices\n";
  if (c.smallest_dihedral) s << "smallest dihedral angle: " << c.smallest_dihedral->dump() << '\n';
  return s.str();
}

}  // namespace sdg::verify
