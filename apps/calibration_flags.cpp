#include "apps/calibration_flags.h"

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

void add_board_flags(CLI::App& cmd, std::string& board, double& square_m, std::string& out) {
  cmd.add_option("--board", board, "Inner corners of the board (where four squares meet), COLSxROWS")
      ->capture_default_str();
  cmd.add_option("--square", square_m, "Side of one square [m]")->required();
  cmd.add_option("--out", out, "Calibration file to write (OpenCV FileStorage YAML)")->required();
}

vision::ChessboardSpec board_of_flags(const std::string& board, double square_m) {
  const auto size = vision::parse_board_size(board);
  if (!size) throw InputError("--board '" + board + "': expected the inner corners as COLSxROWS, such as 9x6, each 2..100");
  if (!(square_m > 0.0 && square_m <= kMaxBoardSquareM))
    throw InputError("--square: got " + std::to_string(square_m) + ", expected the side of a square in (0, 1] m");
  return {(*size)[0], (*size)[1], square_m};
}

}  // namespace robocop::cli
