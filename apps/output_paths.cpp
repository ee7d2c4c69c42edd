#include "apps/output_paths.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "common/errors.h"

namespace robocop::cli {

void require_writable_target(const std::string& out, const char* what) {
  if (out.empty()) throw InputError(std::string("--out: missing, expected the ") + what + " to write");
  const std::filesystem::path p(out);
  const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError("--out " + out + ": the folder " + dir.string() + " does not exist, expected an existing folder");
  if (std::filesystem::is_directory(p, ec)) throw InputError("--out " + out + ": is a folder, expected a file name");
  // Writable: a temporary file can be made there (what the atomic write will do).
  std::string probe = (dir / ".robocop-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0)
    throw InputError("--out " + out + ": cannot write in the folder " + dir.string() + " (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace robocop::cli
