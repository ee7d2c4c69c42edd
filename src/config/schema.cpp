#include "config/schema.h"

#include <cmath>

namespace robocop::config {

std::string Range::interval() const {
  if (lo == hi && !lo_open && !hi_open) return concat({"= ", num9(lo)});
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && !has_hi) return concat({lo_open ? "> " : ">= ", num9(lo)});
  if (!has_lo && has_hi) return concat({hi_open ? "< " : "<= ", num9(hi)});
  if (!has_lo && !has_hi) return "any";
  return concat({lo_open ? "(" : "[", num9(lo), ", ", num9(hi), hi_open ? ")" : "]"});
}

std::string Range::describe(bool integer) const {
  const std::string noun = integer ? "an integer" : "a number";
  if (lo == hi && !lo_open && !hi_open) return concat({"exactly ", num9(lo)});
  const std::string positive = integer ? "a positive integer" : "a positive number";
  if (lo == 0.0 && !std::isfinite(hi)) return lo_open ? positive : noun + " >= 0";
  if (lo == 0.0 && lo_open && !hi_open) return concat({positive, " up to ", num9(hi)});
  if (!std::isfinite(lo) || !std::isfinite(hi)) return noun + " " + interval();
  return noun + " in " + interval();
}

std::string range_message(double got, const Range& range, bool integer, const char* unit, const char* meaning) {
  const std::string value = integer ? std::to_string(static_cast<long long>(got)) : num9(got);
  std::string msg = concat({"got ", value, ", expected ", range.describe(integer)});
  if (*unit) msg += concat({" [", unit, "]"});
  if (range.lo == range.hi) msg += concat({" (", meaning, ")"});
  return msg;
}

std::string type_name(bool is_int, bool is_bool, bool is_triple) {
  if (is_int) return "integer";
  if (is_bool) return "`true`/`false`";
  if (is_triple) return "list of 3 numbers";
  return "number";
}

}  // namespace robocop::config
