// What the calibration commands (camera-calibrate, stereo-calibrate) share:
// file patterns given on the command line (`--images 'shots/*.png'`)
// expanded, and the board's flags (--board, --square, --out) with their checks.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "vision/camera_calibration.h"

namespace robocop::cli {

// Each pattern's matches (glob(3), sorted), in the order the patterns come.
// InputError naming `flag` and the pattern when one matches no file or
// names folders that cannot be read.
std::vector<std::string> expand_globs(const std::vector<std::string>& patterns, const std::string& flag);

// "a, b, c".
std::string joined(const std::vector<std::string>& names);

// --board (default "9x6"), --square and --out.
void add_board_flags(CLI::App& cmd, std::string& board, double& square_m, std::string& out);
// The board the flags name; InputError naming the flag when --board is not
// COLSxROWS (each 2..100) or --square not in (0, kMaxBoardSquareM].
vision::ChessboardSpec board_of_flags(const std::string& board, double square_m);
inline constexpr double kMaxBoardSquareM = 1.0;  // [m] a printed board's square is smaller

}  // namespace robocop::cli
