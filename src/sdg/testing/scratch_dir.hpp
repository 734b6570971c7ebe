// A fresh, uniquely named folder under the system's temporary directory for a
// test's files, removed with everything in it when the object goes out of
// scope. Tests that run in parallel (ctest -j) or in two builds at once never
// share a file name. Header-only and test-only: nothing in sdg_core includes it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sdg::testing {

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "sdg-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("ScratchDir: mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  // The path of `name` inside the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace sdg::testing
