// Numbers and strings as configuration files and messages print them.
//
// num() gives a double's shortest form that reads back to the same bits
// (0.1 -> "0.1", 1e-05 -> "1e-05"), so a written file reads back exactly;
// num9() gives nine significant digits for messages (what a file says,
// without binary noise: 0.1 + 0.2 -> "0.3"); quoted() makes a YAML
// double-quoted string with control characters escaped.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include "common/vec2.h"

namespace robocop::config {

std::string num(double v);
std::string num9(double v);
std::string point(Vec2 p);   // "[x, y]" with num()
std::string point9(Vec2 p);  // "[x, y]" with num9()
std::string quoted(const std::string& s);
// The parts appended in order (GCC 12 warns, -Wrestrict, on some
// "literal" + std::string expressions; this sidesteps them).
std::string concat(std::initializer_list<std::string_view> parts);

}  // namespace robocop::config
