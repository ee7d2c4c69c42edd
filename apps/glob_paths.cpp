#include "apps/glob_paths.h"

#include <glob.h>

#include "common/errors.h"

namespace robocop::cli {

std::vector<std::string> expand_globs(const std::vector<std::string>& patterns, const std::string& flag) {
  std::vector<std::string> paths;
  for (const std::string& p : patterns) {
    glob_t g{};
    const int rc = ::glob(p.c_str(), GLOB_TILDE, nullptr, &g);
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) paths.emplace_back(g.gl_pathv[i]);
    ::globfree(&g);
    if (rc == GLOB_NOMATCH) throw InputError(flag + " '" + p + "': no file matches");
    if (rc != 0) throw InputError(flag + " '" + p + "': cannot read the folders it names");
  }
  return paths;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace robocop::cli
