// Certified fixture bundles (docs/spec/fixtures.md): the exact input,
// every stage SDG(1) .. SDG(7), the mesh, the trace, the `sdg verify`
// certificate and a manifest with the SHA-256 of every file, the parameter set,
// the rule set and the sdg version. A bundle made from a real scan under
// SDG_DATA_DIR is index-only: it references the scan by path and SHA-256 and
// holds edges and faces as input indices, never a coordinate.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sdg::cli {

struct BundleSource {
  std::string points_path;                   // the points file to read
  std::string data_dir_path;                 // non-empty: points_path is this path under SDG_DATA_DIR (index-only bundle)
  std::vector<std::string> param_overrides;  // "name=value", applied over the defaults
  std::vector<std::string> disabled_rules;   // registry names (sdg rules), the rest are enabled
  // The reading set (docs/spec/readings.md): a profile and NAME=VALUE changes.
  // A manifest without readings is a legacy bundle.
  std::string profile = "legacy";
  std::vector<std::string> readings;
};

// Runs the pipeline and writes the bundle into `dir` (created; existing bundle
// files are replaced). Returns whether the certificate is valid.
bool write_bundle(const BundleSource& source, const std::string& dir, unsigned threads = 1);

// The source recorded in the manifest of the bundle in `dir`; a scan is looked
// up under `data_dir`. Throws InputError when the manifest is unreadable, or
// when a referenced scan is absent or its SHA-256 differs from the recorded one.
BundleSource bundle_source(const std::string& dir, const std::string& data_dir);

// True when the bundle in `dir` references a scan under SDG_DATA_DIR.
bool bundle_needs_data_dir(const std::string& dir);

// The first difference between the bundle in `expected` and the one in
// `actual`, files in manifest order (input, SDG(1) .. SDG(7), mesh, trace,
// certificate, manifest), named by stage and element (edge, face, decision);
// nullopt when every file is byte-identical.
std::optional<std::string> first_bundle_difference(const std::string& expected, const std::string& actual);

}  // namespace sdg::cli
