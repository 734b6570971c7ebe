#include "cli/output_paths.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace sdg::cli {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw std::invalid_argument(option + " " + path + ": " + why);
}

// Creates and removes a probe file in `folder`; the error text when that fails.
std::string probe(const fs::path& folder) {
  const fs::path name = folder / (".sdg-probe." + std::to_string(::getpid()));
  const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(name.c_str());
  return "";
}

void check_folder_accepts(const fs::path& folder, const std::string& option, const std::string& path) {
  std::error_code ec;
  const fs::path shown = folder.empty() ? fs::path(".") : folder;
  if (!fs::exists(shown, ec)) refuse(option, path, "folder " + shown.string() + " does not exist");
  if (!fs::is_directory(shown, ec)) refuse(option, path, shown.string() + " is not a folder");
  if (const std::string error = probe(shown); !error.empty())
    refuse(option, path, "cannot create a file in " + shown.string() + ": " + error);
}

}  // namespace

void check_output_file(const std::string& path, const std::string& option) {
  if (path == "-") return;
  if (path.empty()) refuse(option, "''", "empty path");
  std::error_code ec;
  if (fs::is_directory(path, ec)) refuse(option, path, "is a folder, expected a file name");
  check_folder_accepts(fs::path(path).parent_path(), option, path);
}

void check_output_folder(const std::string& path, const std::string& option) {
  if (path.empty()) refuse(option, "''", "empty path");
  std::error_code ec;
  fs::path existing = fs::path(path);
  if (fs::exists(existing, ec)) {
    if (!fs::is_directory(existing, ec)) refuse(option, path, "exists and is not a folder");
    if (const std::string error = probe(existing); !error.empty())
      refuse(option, path, "cannot create a file in it: " + error);
    return;
  }
  // The nearest existing ancestor must accept the folders to be made.
  existing = fs::absolute(existing, ec).lexically_normal();
  while (existing.has_parent_path() && existing != existing.parent_path() && !fs::exists(existing, ec))
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) refuse(option, path, existing.string() + " is not a folder");
  if (const std::string error = probe(existing); !error.empty())
    refuse(option, path, "cannot create it in " + existing.string() + ": " + error);
}

}  // namespace sdg::cli
