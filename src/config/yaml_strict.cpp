#include "config/yaml_strict.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>

#include "common/errors.h"

namespace robocop::config {

namespace {

// YAML's line breaks are LF, CR LF and a lone CR; the checks below split on LF.
std::string with_lf_breaks(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') out += text[i];
    else if (i + 1 >= text.size() || text[i + 1] != '\n') out += '\n';
  }
  return out;
}

bool is_blank(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] != '#') return false;
  }
  return true;
}

// Line (1-based) of a "---" marker that starts a second document, or 0.
// yaml-cpp 0.7's LoadAll() can loop forever on some malformed input (found by
// fuzzing, e.g. the 34 bytes ",rirrooo%ms[0].i,roo%ms[0]size[1}"), so the file
// is read with Load(), which reads the first document only, and a second
// document is recognised here by its start marker.
int second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int line_no = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t end = std::min(text.find('\n', pos), text.size());
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    auto is_marker = [&line](const char* m) {
      return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t');
    };
    const bool start = is_marker("---");
    if (start && content) return line_no;
    if (is_marker("...")) {
      ended = ended || content;
      continue;
    }
    const size_t first = line.find_first_not_of(" \t", start ? 3 : 0);
    if (first != std::string::npos && line[first] != '#' && !(line[first] == '%' && first == 0)) {
      if (ended) return line_no;  // a bare document after "..."
      content = true;
    }
  }
  return 0;
}

constexpr const char* kCoreTag = "tag:yaml.org,2002:";

// A plain (unquoted) scalar, untagged or with one of the YAML core schema's
// tags in `tags` ("float", "int", "bool"), or a failure naming what was expected.
const std::string& plain_scalar(Ctx& c, const YAML::Node& n, const std::string& path, const std::string& expected,
                                std::initializer_list<const char*> tags = {}) {
  c.marks.emplace(path, n.Mark());
  bool tag_ok = n.Tag() == "?";
  for (const char* t : tags) tag_ok = tag_ok || n.Tag() == std::string(kCoreTag) + t;
  if (!n.IsScalar() || !tag_ok) fail(c, n.Mark(), path, "expected " + expected + ", got " + describe(n));
  return n.Scalar();
}

bool looks_non_finite(std::string s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s == "inf" || s == "infinity" || s == "nan";
}

// Skips one leading '+' (from_chars does not take it) unless a sign follows.
const char* skip_plus(const char* first, const char* last) {
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  return first;
}

}  // namespace

Document load_document(const std::string& text, const std::string& source, const std::string& kind,
                       const std::string& hint) {
  const std::string lf = with_lf_breaks(text);
  Document d{Ctx{source, {}, is_blank(lf)}, {}};
  if (const int line = second_document_line(lf))
    throw InputError(source + ":" + std::to_string(line) + ":1: a second YAML document, expected one " + kind + " per file");
  try {
    d.root = YAML::Load(lf);
  } catch (const YAML::Exception& e) {
    throw InputError(where(source, e.mark) + ": YAML syntax error: " + e.msg + ", expected " + hint);
  }
  return d;
}

std::string read_text_file(const std::string& path, const std::string& kind, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, expected the " + kind + " file itself");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open the " + kind + " file (" + std::generic_category().message(errno) + ")");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path + ": the " + kind + " file is " + std::to_string(size) + " bytes, expected at most " +
                     std::to_string(max_bytes));
  std::string text(static_cast<size_t>(std::min<std::uintmax_t>(max_bytes, ec ? max_bytes : size)) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(path + ": cannot read the " + kind + " file");
  text.resize(static_cast<size_t>(in.gcount()));
  if (text.size() > max_bytes)
    throw InputError(path + ": the " + kind + " file is over " + std::to_string(max_bytes) + " bytes");
  return text;
}

std::string where(const std::string& source, const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void fail(const Ctx& c, const YAML::Mark& m, const std::string& path, const std::string& what) {
  throw InputError(where(c.source, m) + ": " + (path.empty() ? "" : path + ": ") + what);
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (an empty value)";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size()) + (n.size() == 1 ? " element" : " elements");
    case YAML::NodeType::Scalar: {
      if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
      std::string tag;
      if (n.Tag() != "?")
        tag = " tagged " + (n.Tag().rfind(kCoreTag, 0) == 0 ? "!!" + n.Tag().substr(std::string(kCoreTag).size()) : n.Tag());
      return "'" + n.Scalar() + "'" + tag;
    }
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

YAML::Mark mark_for(const Ctx& c, std::string path) {
  while (!path.empty()) {
    const auto it = c.marks.find(path);
    if (it != c.marks.end()) return it->second;
    const size_t cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.erase(cut);
  }
  return YAML::Mark::null_mark();
}

double read_double(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "a number", {"float", "int"});
  if (looks_non_finite(s)) fail(c, n.Mark(), path, "expected a finite number, got '" + s + "'");
  const char* last = s.data() + s.size();
  const char* first = skip_plus(s.data(), last);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(v)))
    fail(c, n.Mark(), path, "expected a finite number, got '" + s + "' (out of range)");
  if (ec != std::errc() || ptr != last || first == last) fail(c, n.Mark(), path, "expected a number, got '" + s + "'");
  return v;
}

long long read_integer(Ctx& c, const YAML::Node& n, const std::string& path, long long lo, long long hi) {
  const std::string& s = plain_scalar(c, n, path, "an integer", {"int"});
  const char* last = s.data() + s.size();
  const char* first = skip_plus(s.data(), last);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last || v < lo || v > hi) {
    const bool any_int = (lo == std::numeric_limits<int>::min() && hi == std::numeric_limits<int>::max()) ||
                         (lo == std::numeric_limits<long long>::min() && hi == std::numeric_limits<long long>::max());
    fail(c, n.Mark(), path,
         (any_int ? std::string("expected an integer")
                  : "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]") +
             ", got '" + s + "'");
  }
  return v;
}

int read_int(Ctx& c, const YAML::Node& n, const std::string& path) {
  return static_cast<int>(
      read_integer(c, n, path, std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

std::uint64_t read_u64(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "a non-negative integer", {"int"});
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
    fail(c, n.Mark(), path, "expected a non-negative integer below 2^64, got '" + s + "'");
  return v;
}

bool read_bool(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "true or false", {"bool"});
  if (s == "true") return true;
  if (s == "false") return false;
  fail(c, n.Mark(), path, "expected true or false, got '" + s + "'");
}

std::string read_string(Ctx& c, const YAML::Node& n, const std::string& path) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsScalar()) fail(c, n.Mark(), path, "expected a string, got " + describe(n));
  return n.Scalar();
}

Vec2 read_point(Ctx& c, const YAML::Node& n, const std::string& path, const char* what) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsSequence() || n.size() != 2)
    fail(c, n.Mark(), path, std::string("expected ") + what + " (a list of 2 numbers), got " + describe(n));
  return {read_double(c, n[0], index(path, 0)), read_double(c, n[1], index(path, 1))};
}

std::array<double, 3> read_triple(Ctx& c, const YAML::Node& n, const std::string& path, const char* what) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsSequence() || n.size() != 3) fail(c, n.Mark(), path, std::string("expected ") + what + ", got " + describe(n));
  std::array<double, 3> v{};
  for (size_t i = 0; i < 3; ++i) v[i] = read_double(c, n[i], index(path, i));
  return v;
}

const YAML::Node& require_list(Ctx& c, const YAML::Node& n, const std::string& path, const std::string& expected) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsSequence()) fail(c, n.Mark(), path, "expected " + expected + ", got " + describe(n));
  return n;
}

MapView::MapView(Ctx& c, const YAML::Node& node, std::string path, std::vector<std::string> keys)
    : c_(c), node_(node), path_(std::move(path)), keys_(std::move(keys)) {
  c_.marks.emplace(path_, node.Mark());
  if (!node.IsMap()) fail(c_, node.Mark(), path_, "expected a map, got " + describe(node));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const YAML::Node& key = kv.first;
    const std::string name = key.IsScalar() ? key.Scalar() : std::string("<") + describe(key) + ">";
    if (std::find(keys_.begin(), keys_.end(), name) == keys_.end()) {
      std::string allowed;
      for (const std::string& k : keys_) allowed += (allowed.empty() ? "" : ", ") + k;
      fail(c_, key.Mark(), join(path_, name), "unknown key, expected one of: " + allowed);
    }
    if (!seen.insert(name).second) fail(c_, key.Mark(), join(path_, name), "duplicate key, expected each key once per map");
    values_.emplace(name, kv.second);
  }
}

const YAML::Node* MapView::find(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

const YAML::Node& MapView::require(const std::string& key, const std::string& expected) const {
  const YAML::Node* n = find(key);
  if (!n) fail(c_, node_.Mark(), path(key), "missing key, expected " + expected);
  return *n;
}

void check_version(const MapView& top, const std::string& key, int version) {
  const std::string expected = "the format version '" + key + ": " + std::to_string(version) + "'";
  const YAML::Node& v = top.require(key, expected);
  if (read_integer(top.ctx(), v, key, 0, std::numeric_limits<int>::max()) != version)
    fail(top.ctx(), v.Mark(), key,
         "unsupported format version " + v.Scalar() + ", expected " + std::to_string(version));
}

}  // namespace robocop::config
