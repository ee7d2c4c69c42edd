// Checks on the CLI's output paths, made before any work starts, so that a
// typo in a folder name is bad input (exit 2), not a failure after the work.
#pragma once

#include <string>

namespace robocop::cli {

// `out` must be given, its folder must exist and take a new file (probed with
// a temporary file, removed at once), and `out` must not be a folder.
// `what` names the file in the message ("arena file", "PNG image").
void require_writable_target(const std::string& out, const char* what);

}  // namespace robocop::cli
