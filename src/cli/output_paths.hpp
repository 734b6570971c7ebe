// Checks, before any input is read or any step computed, that each output a
// command was asked for can be written: its folder exists, is a folder and
// accepts a new file (tried by creating and removing a probe file, which also
// holds for root and read-only file systems), and the path is not a folder.
// A failure throws std::invalid_argument naming the option, so the command
// exits with status 2 at once and writes nothing.
#pragma once

#include <string>

namespace sdg::cli {

// FILE for `option` ("-o", "--report", ...); "-" (standard output) always passes.
void check_output_file(const std::string& path, const std::string& option);

// DIR for `option`, created later if missing: its nearest existing ancestor
// must be a folder that accepts new entries.
void check_output_folder(const std::string& path, const std::string& option);

}  // namespace sdg::cli
