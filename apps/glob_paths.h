// File patterns given on the command line (`--images 'shots/*.png'`), expanded.
#pragma once

#include <string>
#include <vector>

namespace robocop::cli {

// Each pattern's matches (glob(3), sorted), in the order the patterns come.
// InputError naming `flag` and the pattern when one matches no file or
// names folders that cannot be read.
std::vector<std::string> expand_globs(const std::vector<std::string>& patterns, const std::string& flag);

// "a, b, c".
std::string joined(const std::vector<std::string>& names);

}  // namespace robocop::cli
