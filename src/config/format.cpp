#include "config/format.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace robocop::config {

std::string num(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number");
  return std::string(buf, ptr);
}

std::string num9(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace {
std::string pair(const std::string& x, const std::string& y) {
  std::string s(1, '[');  // built by appending: GCC 12 warns (-Wrestrict) on "[" + std::string
  s += x;
  s += ", ";
  s += y;
  s += ']';
  return s;
}
}  // namespace

std::string point(Vec2 p) { return pair(num(p.x), num(p.y)); }
std::string point9(Vec2 p) { return pair(num9(p.x), num9(p.y)); }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view p : parts) out += p;
  return out;
}

}  // namespace robocop::config
