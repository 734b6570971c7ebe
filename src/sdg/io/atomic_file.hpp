// Writes a file so that it either appears whole or not at all: the content is
// written to a temporary file beside the target and renamed over it only when
// complete. No partial output survives an error (docs/spec/input.md).
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace sdg {

// Calls write(stream) on a temporary file, then renames it to path.
// On any exception the temporary file is removed and the exception rethrown.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace sdg
