// sdg-check-example: compares a certificate of `sdg verify --points ... --json`
// with the known truth of a generated example (tools/examples/examples.tsv)
// and prints one line: the topology found against the truth. Certified means:
// valid (no violation), every input point interpolated, and the true number of
// components and boundary loops, the true genus of every component (as a
// multiset) and the true orientability. Exit 0 certified, 1 not, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string genus_list(const nlohmann::json& per_component) {
  std::vector<std::string> g;
  for (const auto& c : per_component) g.push_back(c["genus"].is_null() ? "-" : std::to_string(c["genus"].get<long>()));
  std::sort(g.begin(), g.end());
  std::string out;
  for (const auto& s : g) out += (out.empty() ? "" : ",") + s;
  return out.empty() ? "none" : out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"sdg-check-example: certificate against the known topology of a generated example"};
  std::string name, certificate, genus, orientable;
  long components = 0, loops = 0;
  app.add_option("name", name, "Example name (printed)")->required();
  app.add_option("certificate", certificate, "Certificate JSON of sdg verify --points")->required();
  app.add_option("--components", components, "True number of components")->required();
  app.add_option("--boundary-loops", loops, "True number of boundary loops")->required();
  app.add_option("--genus", genus, "True genus per component, sorted, comma separated ('-': non-orientable)")->required();
  app.add_option("--orientable", orientable, "yes or no")->required()->check(CLI::IsMember({"yes", "no"}));
  CLI11_PARSE(app, argc, argv);
  std::ifstream in(certificate);
  nlohmann::json c;
  try {
    in >> c;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sdg-check-example: %s: %s\n", certificate.c_str(), e.what());
    return 2;
  }
  const auto& t = c["topology"];
  const auto& ip = c["interpolation"];
  const long missing = ip.is_null() ? -1 : ip["input_points"].get<long>() - ip["used_points"].get<long>();
  bool all_orientable = true;
  for (const auto& comp : t["per_component"]) all_orientable = all_orientable && comp["orientable"].get<bool>();
  std::string violations;
  for (const auto& v : c["violations"]) {
    violations += (violations.empty() ? "" : ",") + v["check"].get<std::string>() + ":" + std::to_string(v["count"].get<long>());
  }
  const std::string found_genus = genus_list(t["per_component"]);
  const bool ok = c["valid"].get<bool>() && missing == 0 && t["components"].get<long>() == components &&
                  t["boundary_loops"].get<long>() == loops && found_genus == genus &&
                  all_orientable == (orientable == "yes");
  std::ostringstream line;
  line << (ok ? "CERTIFIED " : "FAILED    ") << name << ": components " << t["components"].get<long>() << "/"
       << components << ", boundary loops " << t["boundary_loops"].get<long>() << "/" << loops << ", genus "
       << found_genus << "/" << genus << ", orientable " << (all_orientable ? "yes" : "no") << "/" << orientable
       << ", points missing " << missing << ", violations " << (violations.empty() ? "none" : violations);
  std::printf("%s\n", line.str().c_str());
  return ok ? 0 : 1;
}
