// Strict reading of YAML configuration files (arena, robot): every value is
// checked for its type, every map for unknown and duplicate keys, and every
// error is a robocop::InputError that names the file, the line and column,
// the key path and what was expected:
//   "<source>:<line>:<column>: <key path>: <what was wrong>, expected <what>"
//
// Numbers must be plain (unquoted, untagged) decimal scalars that fit a
// double and are finite; integers must be integers in range; booleans are
// `true` or `false`. A file holds one YAML document: a second one (after
// `---` or `...`) is an error. The position of every node read is kept by key
// path, so semantic checks made after reading can report a line too
// (mark_for()).
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/vec2.h"

namespace robocop::config {

// Parsing state: the source name for messages, and the position of every
// node read, by key path.
struct Ctx {
  std::string source;
  std::map<std::string, YAML::Mark> marks;
  bool blank = false;  // the text is only whitespace and comments
};

// A file's text parsed into one YAML document (syntax errors and a second
// document are InputErrors). `root` is null for an empty file.
struct Document {
  Ctx ctx;
  YAML::Node root;
};
// `kind` names the file in messages ("arena", "robot"); `hint` says what the
// top level should be ("a YAML map (docs/arena.md)").
Document load_document(const std::string& text, const std::string& source, const std::string& kind,
                       const std::string& hint);
// Reads a whole file; an InputError names it if it is a folder, cannot be
// read, or is larger than `max_bytes` (checked before reading it whole).
std::string read_text_file(const std::string& path, const std::string& kind, std::uintmax_t max_bytes);

std::string where(const std::string& source, const YAML::Mark& m);
[[noreturn]] void fail(const Ctx& c, const YAML::Mark& m, const std::string& path, const std::string& what);
// "a map", "a list of 3 elements", "'abc'", "the quoted string \"5\"", ...
std::string describe(const YAML::Node& n);
std::string join(const std::string& path, const std::string& key);
std::string index(const std::string& path, size_t i);
// Position of the closest recorded ancestor of `path` ("rooms[1].line[0]" ->
// "rooms[1].line" -> "rooms[1]" -> "rooms").
YAML::Mark mark_for(const Ctx& c, std::string path);

double read_double(Ctx& c, const YAML::Node& n, const std::string& path);
long long read_integer(Ctx& c, const YAML::Node& n, const std::string& path, long long lo, long long hi);
int read_int(Ctx& c, const YAML::Node& n, const std::string& path);
std::uint64_t read_u64(Ctx& c, const YAML::Node& n, const std::string& path);
bool read_bool(Ctx& c, const YAML::Node& n, const std::string& path);
std::string read_string(Ctx& c, const YAML::Node& n, const std::string& path);
// A list of exactly 2 numbers; `what` describes it in messages.
Vec2 read_point(Ctx& c, const YAML::Node& n, const std::string& path, const char* what);
// A list of exactly 3 numbers.
std::array<double, 3> read_triple(Ctx& c, const YAML::Node& n, const std::string& path, const char* what);
const YAML::Node& require_list(Ctx& c, const YAML::Node& n, const std::string& path, const std::string& expected);

// One of `names`, by name.
template <typename E, size_t N>
E read_enum(Ctx& c, const YAML::Node& n, const std::string& path,
            const std::array<std::pair<const char*, E>, N>& names) {
  std::string options;
  for (const auto& [name, value] : names) options += (options.empty() ? "" : ", ") + std::string(name);
  c.marks.emplace(path, n.Mark());
  if (!n.IsScalar() || n.Tag() != "?")
    fail(c, n.Mark(), path, "expected one of " + options + ", got " + describe(n));
  for (const auto& [name, value] : names)
    if (n.Scalar() == name) return value;
  fail(c, n.Mark(), path, "expected one of " + options + ", got '" + n.Scalar() + "'");
}

// A YAML map whose keys are checked against a fixed list: unknown and
// duplicate keys are errors, required keys are looked up with require().
class MapView {
public:
  MapView(Ctx& c, const YAML::Node& node, std::string path, std::vector<std::string> keys);

  Ctx& ctx() const { return c_; }
  std::string path(const std::string& key) const { return join(path_, key); }
  const YAML::Node* find(const std::string& key) const;
  const YAML::Node& require(const std::string& key, const std::string& expected) const;

private:
  Ctx& c_;
  YAML::Node node_;  // a handle (cheap to copy): callers pass temporaries such as list[i]
  std::string path_;
  std::vector<std::string> keys_;
  std::map<std::string, YAML::Node> values_;
};

// The format-version key at the top of a file ("robocop_arena: 1"): required,
// and equal to `version`.
void check_version(const MapView& top, const std::string& key, int version);

}  // namespace robocop::config
