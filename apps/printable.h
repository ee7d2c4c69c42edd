// Text from the user (file contents, names, paths) made safe to print on a
// terminal: control characters (ANSI escapes among them) and DEL are shown
// as \xNN, so an arena named "\x1b[2J" cannot clear the screen.
#pragma once

#include <string>

namespace robocop::cli {

std::string printable(const std::string& text);

}  // namespace robocop::cli
