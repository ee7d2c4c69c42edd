// Atomic file output: the bytes go to a temporary file in the target's folder,
// are flushed to disk, and the temporary is renamed over the target, so a
// reader sees either the old file or the complete new one, never a part.
//
// Failures (folder missing or unwritable, disk full) throw std::runtime_error
// naming the target path and the system's reason; the temporary is removed.
#pragma once

#include <string>
#include <string_view>

namespace robocop::config {

void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace robocop::config
