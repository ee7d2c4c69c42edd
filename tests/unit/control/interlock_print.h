// gtest prints an InterlockReason by its text (in failure messages).
#pragma once

#include <ostream>

#include "control/fire_interlock.h"

namespace robocop::control {

inline void PrintTo(InterlockReason r, std::ostream* os) { *os << to_string(r); }

}  // namespace robocop::control
