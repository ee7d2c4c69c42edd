// A configuration section's schema, written once: one table of fields per
// section (key, member, range, unit, meaning) that the reader, the writer,
// the validator, the round-trip comparison and the documentation all walk.
//
// A Field<S> names one scalar member of struct S (a number, an integer, a
// boolean or a list of three numbers) with the closed or open range it must
// lie in. read_fields() reads the keys a file gives (the others keep their
// defaults), check_fields() reports the first value outside its range as a
// key path and a message "got V, expected a number in (0, 2] [m]",
// write_fields() writes "key: value" lines (all, or only those that differ
// from a base), fields_equal() compares two structs field by field and
// keys_table() renders the section as a Markdown table for the docs.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "config/format.h"
#include "config/yaml_strict.h"

namespace robocop::config {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// [lo, hi] with either end open; an infinite end is no bound.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  // "(0, 2]", "> 0", ">= 0", "= 5" (for tables).
  std::string interval() const;
  // "a number in (0, 2]", "a positive number", "a number >= 0", "an integer
  // in [1, 4096]", "exactly 5" (for messages).
  std::string describe(bool integer) const;
};

constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range positive(double hi = kInf) { return {0.0, hi, true, false}; }
constexpr Range at_least(double lo) { return {lo, kInf, false, false}; }

template <class S>
struct Field {
  using Member = std::variant<double S::*, int S::*, bool S::*, std::array<double, 3> S::*>;
  const char* key;
  Member member;
  Range range;          // every element of a triple lies in it; ignored for booleans
  const char* unit;     // "m", "deg", "Hz", ... ("" for a pure number)
  const char* meaning;  // one line for the docs table
};

// An issue found by a check: the key path and what was wrong, expected what.
struct Issue {
  std::string path;
  std::string message;
};

template <class S>
std::vector<std::string> keys_of(std::span<const Field<S>> fields, std::vector<std::string> extra = {}) {
  std::vector<std::string> keys;
  for (const Field<S>& f : fields) keys.emplace_back(f.key);
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

std::string range_message(double got, const Range& range, bool integer, const char* unit, const char* meaning);

// Reads the keys of `fields` that map `m` gives into `out`; a value out of its
// field's range fails at once, at the value's line and column.
template <class S>
void read_fields(const MapView& m, S& out, std::span<const Field<S>> fields) {
  for (const Field<S>& f : fields) {
    const YAML::Node* n = m.find(f.key);
    if (!n) continue;
    const std::string path = m.path(f.key);
    Ctx& c = m.ctx();
    const auto in_range = [&](double v, bool integer, const std::string& at) {
      if (!f.range.contains(v)) fail(c, c.marks.at(at), at, range_message(v, f.range, integer, f.unit, f.meaning));
    };
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<T, double>) {
            out.*member = read_double(c, *n, path);
            in_range(out.*member, false, path);
          } else if constexpr (std::is_same_v<T, int>) {
            const long long v = read_integer(c, *n, path, std::numeric_limits<long long>::min(),
                                             std::numeric_limits<long long>::max());
            in_range(static_cast<double>(v), true, path);
            out.*member = static_cast<int>(v);  // every int field's range lies inside int
          } else if constexpr (std::is_same_v<T, bool>) {
            out.*member = read_bool(c, *n, path);
          } else {
            out.*member = read_triple(c, *n, path, "a list of 3 numbers");
            for (size_t i = 0; i < 3; ++i) in_range((out.*member)[i], false, index(path, i));
          }
        },
        f.member);
  }
}

template <class S>
std::optional<Issue> check_fields(const std::string& section, const S& v, std::span<const Field<S>> fields) {
  for (const Field<S>& f : fields) {
    std::optional<Issue> found;
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(v.*member)>;
          if constexpr (std::is_same_v<T, std::array<double, 3>>) {
            for (size_t i = 0; i < 3 && !found; ++i)
              if (!f.range.contains((v.*member)[i]))
                found = Issue{index(join(section, f.key), i),
                              range_message((v.*member)[i], f.range, false, f.unit, f.meaning)};
          } else if constexpr (!std::is_same_v<T, bool>) {
            const double x = static_cast<double>(v.*member);
            if (!f.range.contains(x))
              found = Issue{join(section, f.key), range_message(x, f.range, std::is_same_v<T, int>, f.unit, f.meaning)};
          }
        },
        f.member);
    if (found) return found;
  }
  return std::nullopt;
}

template <class S>
bool field_equal(const S& a, const S& b, const Field<S>& f) {
  return std::visit([&](auto member) { return a.*member == b.*member; }, f.member);
}

template <class S>
bool fields_equal(const S& a, const S& b, std::span<const Field<S>> fields) {
  for (const Field<S>& f : fields)
    if (!field_equal(a, b, f)) return false;
  return true;
}

template <class S>
std::string field_value(const S& v, const Field<S>& f) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = std::remove_cvref_t<decltype(v.*member)>;
        if constexpr (std::is_same_v<T, double>) return num(v.*member);
        if constexpr (std::is_same_v<T, int>) return std::to_string(v.*member);
        if constexpr (std::is_same_v<T, bool>) return v.*member ? "true" : "false";
        if constexpr (std::is_same_v<T, std::array<double, 3>>)
          return concat({"[", num((v.*member)[0]), ", ", num((v.*member)[1]), ", ", num((v.*member)[2]), "]"});
      },
      f.member);
}

// "  key: value\n" for every field (or only those differing from `*base`).
template <class S>
std::string write_fields(int indent, const S& v, std::span<const Field<S>> fields, const S* base = nullptr) {
  std::string out;
  for (const Field<S>& f : fields) {
    if (base && field_equal(v, *base, f)) continue;
    out += concat({std::string(static_cast<size_t>(indent), ' '), f.key, ": ", field_value(v, f), "\n"});
  }
  return out;
}

std::string type_name(bool is_int, bool is_bool, bool is_triple);

// | key | type | default | range | meaning | — one row per field, defaults from `defaults`.
template <class S>
std::string keys_table(const S& defaults, std::span<const Field<S>> fields) {
  std::string out = "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const Field<S>& f : fields) {
    std::string type, range;
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(defaults.*member)>;
          type = type_name(std::is_same_v<T, int>, std::is_same_v<T, bool>, std::is_same_v<T, std::array<double, 3>>);
          range = std::is_same_v<T, bool> ? "" : f.range.interval();
        },
        f.member);
    out += concat({"| `", f.key, "` | ", type, " | ", field_value(defaults, f), *f.unit ? " " : "", f.unit, " | ",
                   range, " | ", f.meaning, " |\n"});
  }
  return out;
}

}  // namespace robocop::config
