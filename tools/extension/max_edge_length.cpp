// A user-defined rule through the library API (docs/spec/rules.md): the
// Maximum Edge Length Rule — an edge to be inserted (Steps 2, 5, 6, and the
// closing edge of a Step 7 triangle) must not be longer than L. It has the
// shape of the built-in rules: a function of the context and the candidate
// returning accept or the witness that rejects it (here none: the edge itself
// is too long), decided exactly (squared lengths of rationals).
//
// Usage: sdg_max_edge_length POINTS L [--disable NAME]...
//   L: a decimal, or "none" to run without the rule. Prints the rule set and
//   the mesh's faces, objects and boundary loops.
#include <sdg/io/decimal.hpp>
#include <sdg/io/raw_mesh.hpp>
#include <sdg/sdg.hpp>

#include <iostream>
#include <string>

namespace {

// Refuses ab when |ab| > max_length (exact: |ab|² > L²).
sdg::UserRule<sdg::EdgeRule> max_edge_length_rule(const sdg::Rational& max_length) {
  const sdg::Rational limit = max_length * max_length;
  return {"max_edge_length", "a new edge is at most L long", {2, 5, 6, 7},
          [limit](const sdg::RuleContext& context, const sdg::EdgeCandidate& c) {
            const auto& p = context.points.points;
            if (sdg::squared_distance(p[c.edge.first], p[c.edge.second]) > limit) return sdg::Verdict::reject();
            return sdg::Verdict::accept();
          }};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: sdg_max_edge_length POINTS L|none [--disable NAME]...\n";
    return 2;
  }
  try {
    sdg::Options options;
    options.trace = true;
    const std::string length = argv[2];
    if (length != "none") {
      const auto value = sdg::parse_decimal(length);
      if (!value || sgn(*value) <= 0) throw std::invalid_argument("L must be a positive decimal, not " + length);
      options.rules.add_edge_rule(max_edge_length_rule(*value));
    }
    for (int i = 3; i + 1 < argc; i += 2) {
      if (std::string(argv[i]) != "--disable") throw std::invalid_argument(std::string("unknown option ") + argv[i]);
      options.rules.disable(argv[i + 1]);
    }
    const sdg::Result result = sdg::reconstruct(sdg::read_mesh_file(argv[1]).vertices, sdg::Params(), options);
    std::size_t refused = 0;
    for (const sdg::Decision& d : result.trace.decisions()) refused += d.rule == "max_edge_length" ? 1 : 0;
    std::cout << "rules: " << options.rules.summary() << '\n'
              << "faces " << result.report.faces << " objects " << result.report.objects << " boundary_loops "
              << result.report.boundary_loops << " refused_by_max_edge_length " << refused << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "sdg_max_edge_length: " << e.what() << '\n';
    return 2;
  }
}
