// The colour classes vision tells apart, and their one-hot bits.
//
// Every classified pixel carries at most one class, stored as a one-hot bit in
// a byte (0 = no class), so that masks of one class are a single AND and run
// extraction can compare bytes. Names are the ones used in colours files and on
// the command line.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace robocop::vision {

enum class ColourClass : std::uint8_t { Criminal = 0, Hostage = 1, Line = 2, Door = 3 };

inline constexpr int kNumClasses = 4;

constexpr std::uint8_t class_bit(ColourClass c) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(c));
}

// Class of a one-hot bit; the bit must be one of class_bit()'s values.
constexpr ColourClass class_of_bit(std::uint8_t bit) {
  return bit == 1 ? ColourClass::Criminal
       : bit == 2 ? ColourClass::Hostage
       : bit == 4 ? ColourClass::Line
                  : ColourClass::Door;
}

constexpr const char* class_name(ColourClass c) {
  switch (c) {
    case ColourClass::Criminal: return "criminal";
    case ColourClass::Hostage: return "hostage";
    case ColourClass::Line: return "line";
    case ColourClass::Door: return "door";
  }
  return "?";
}

inline std::optional<ColourClass> parse_class(std::string_view name) {
  for (int i = 0; i < kNumClasses; ++i) {
    const auto c = static_cast<ColourClass>(i);
    if (name == class_name(c)) return c;
  }
  return std::nullopt;
}

}  // namespace robocop::vision
