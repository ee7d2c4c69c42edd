#include "sim/arena_yaml.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "common/errors.h"
#include "sim/arena_validate.h"
#include "sim/atomic_file.h"

namespace robocop::sim {

namespace {

// ---------------------------------------------------------------- reading

// Parsing state: the source name for messages, and the position of every
// node read, by key path, so semantic issues can be reported with a line.
struct Ctx {
  std::string source;
  std::map<std::string, YAML::Mark> marks;
  bool blank = false;  // the text is only whitespace and comments
};

std::string where(const std::string& source, const YAML::Mark& m) {
  if (m.is_null() || m.line < 0) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] void fail(const Ctx& c, const YAML::Mark& m, const std::string& path,
                       const std::string& what) {
  throw InputError(where(c.source, m) + ": " + (path.empty() ? "" : path + ": ") + what);
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (an empty value)";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size()) + (n.size() == 1 ? " element" : " elements");
    case YAML::NodeType::Scalar:
      return (n.Tag() == "!" ? "the quoted string \"" : "'") + n.Scalar() +
             (n.Tag() == "!" ? "\"" : "'");
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string index(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// A plain (unquoted) scalar, or a failure naming what was expected.
const std::string& plain_scalar(Ctx& c, const YAML::Node& n, const std::string& path,
                                const std::string& expected) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsScalar() || n.Tag() != "?") fail(c, n.Mark(), path, "expected " + expected + ", got " + describe(n));
  return n.Scalar();
}

bool looks_non_finite(std::string s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.erase(0, 1);
  if (!s.empty() && s[0] == '.') s.erase(0, 1);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s == "inf" || s == "infinity" || s == "nan";
}

double read_double(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "a number");
  if (looks_non_finite(s)) fail(c, n.Mark(), path, "expected a finite number, got '" + s + "'");
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(v)))
    fail(c, n.Mark(), path, "expected a finite number, got '" + s + "' (out of range)");
  if (ec != std::errc() || ptr != last || first == last)
    fail(c, n.Mark(), path, "expected a number, got '" + s + "'");
  return v;
}

long long read_integer(Ctx& c, const YAML::Node& n, const std::string& path, long long lo,
                       long long hi) {
  const std::string& s = plain_scalar(c, n, path, "an integer");
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last || v < lo || v > hi) {
    const bool any_int = lo == std::numeric_limits<int>::min() && hi == std::numeric_limits<int>::max();
    fail(c, n.Mark(), path,
         (any_int ? std::string("expected an integer")
                  : "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]") +
             ", got '" + s + "'");
  }
  return v;
}

int read_int(Ctx& c, const YAML::Node& n, const std::string& path) {
  return static_cast<int>(read_integer(c, n, path, std::numeric_limits<int>::min(),
                                       std::numeric_limits<int>::max()));
}

std::uint64_t read_u64(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "a non-negative integer");
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty())
    fail(c, n.Mark(), path, "expected a non-negative integer below 2^64, got '" + s + "'");
  return v;
}

bool read_bool(Ctx& c, const YAML::Node& n, const std::string& path) {
  const std::string& s = plain_scalar(c, n, path, "true or false");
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

template <typename E, size_t N>
E read_enum(Ctx& c, const YAML::Node& n, const std::string& path,
            const std::array<std::pair<const char*, E>, N>& names) {
  std::string options;
  for (const auto& [name, value] : names) options += (options.empty() ? "" : ", ") + std::string(name);
  const std::string& s = plain_scalar(c, n, path, "one of " + options);
  for (const auto& [name, value] : names)
    if (s == name) return value;
  fail(c, n.Mark(), path, "expected one of " + options + ", got '" + s + "'");
}

constexpr std::array<std::pair<const char*, WallSide>, 4> kWallNames{{
    {"west", WallSide::West}, {"east", WallSide::East}, {"south", WallSide::South}, {"north", WallSide::North}}};
constexpr std::array<std::pair<const char*, TargetKind>, 2> kTargetNames{{
    {"criminal", TargetKind::Criminal}, {"hostage", TargetKind::Hostage}}};
constexpr std::array<std::pair<const char*, PatchKind>, 3> kPatchNames{{
    {"red_patch", PatchKind::RedPatch}, {"green_patch", PatchKind::GreenPatch}, {"red_light", PatchKind::RedLight}}};

// A YAML map whose keys are checked against a fixed list: unknown and
// duplicate keys are errors, required keys are looked up with require().
class MapView {
public:
  MapView(Ctx& c, const YAML::Node& node, std::string path, std::initializer_list<const char*> keys)
      : c_(c), node_(node), path_(std::move(path)), keys_(keys.begin(), keys.end()) {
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

  std::string path(const std::string& key) const { return join(path_, key); }
  const YAML::Node* find(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : &it->second;
  }
  const YAML::Node& require(const std::string& key, const std::string& expected) const {
    const YAML::Node* n = find(key);
    if (!n) fail(c_, node_.Mark(), path(key), "missing key, expected " + expected);
    return *n;
  }

  void opt(const char* key, double& out) const {
    if (const YAML::Node* n = find(key)) out = read_double(c_, *n, path(key));
  }
  void opt(const char* key, int& out) const {
    if (const YAML::Node* n = find(key)) out = read_int(c_, *n, path(key));
  }
  void opt(const char* key, bool& out) const {
    if (const YAML::Node* n = find(key)) out = read_bool(c_, *n, path(key));
  }

private:
  Ctx& c_;
  YAML::Node node_;  // a handle (cheap to copy): callers pass temporaries such as list[i]
  std::string path_;
  std::vector<std::string> keys_;
  std::map<std::string, YAML::Node> values_;
};

void read_geometry(Ctx& c, const YAML::Node& n, Arena& a) {
  const MapView m(c, n, "geometry", {"wall_height_m", "line_width_m", "line_corner_radius_m",
                                     "target_diameter_m", "target_height_m", "door_frame_m"});
  m.opt("wall_height_m", a.wall_height_m);
  m.opt("line_width_m", a.line_width_m);
  m.opt("line_corner_radius_m", a.line_corner_radius_m);
  m.opt("target_diameter_m", a.target_diameter_m);
  m.opt("target_height_m", a.target_height_m);
  m.opt("door_frame_m", a.door_frame_m);
}

void read_lighting(Ctx& c, const YAML::Node& n, Lighting& l) {
  const MapView m(c, n, "lighting", {"ambient", "headlight_intensity", "headlight_half_angle_deg",
                                     "read_noise_dn", "shot_noise_gain", "colour_cast", "vignetting"});
  m.opt("ambient", l.ambient);
  m.opt("headlight_intensity", l.headlight_intensity);
  m.opt("headlight_half_angle_deg", l.headlight_half_angle_deg);
  m.opt("read_noise_dn", l.read_noise_dn);
  m.opt("shot_noise_gain", l.shot_noise_gain);
  if (const YAML::Node* cast = m.find("colour_cast")) {
    const std::string p = m.path("colour_cast");
    c.marks.emplace(p, cast->Mark());
    if (!cast->IsSequence() || cast->size() != 3)
      fail(c, cast->Mark(), p, "expected 3 channel gains [b, g, r], got " + describe(*cast));
    for (size_t i = 0; i < 3; ++i) l.colour_cast[i] = read_double(c, (*cast)[i], index(p, i));
  }
  m.opt("vignetting", l.vignetting);
}

void read_camera(Ctx& c, const YAML::Node& n, robot::CameraParams& cam) {
  const MapView m(c, n, "camera", {"width_px", "height_px", "hfov_deg", "height_m", "tilt_deg",
                                   "forward_m", "rate_hz", "stereo", "baseline_m"});
  m.opt("width_px", cam.width_px);
  m.opt("height_px", cam.height_px);
  m.opt("hfov_deg", cam.hfov_deg);
  m.opt("height_m", cam.height_m);
  m.opt("tilt_deg", cam.tilt_deg);
  m.opt("forward_m", cam.forward_m);
  m.opt("rate_hz", cam.rate_hz);
  m.opt("stereo", cam.stereo);
  m.opt("baseline_m", cam.baseline_m);
}

void read_robot(Ctx& c, const YAML::Node& n, robot::RobotDescription& r) {
  const MapView m(c, n, "robot",
                  {"wheel_radius_m", "wheel_separation_m", "max_wheel_speed_radps",
                   "motor_time_constant_s", "slip_noise", "length_m", "width_m", "tackle_speed_mps",
                   "line_sensors", "shooter"});
  m.opt("wheel_radius_m", r.wheel_radius_m);
  m.opt("wheel_separation_m", r.wheel_separation_m);
  m.opt("max_wheel_speed_radps", r.max_wheel_speed_radps);
  m.opt("motor_time_constant_s", r.motor_time_constant_s);
  m.opt("slip_noise", r.slip_noise);
  m.opt("length_m", r.length_m);
  m.opt("width_m", r.width_m);
  m.opt("tackle_speed_mps", r.tackle_speed_mps);
  if (const YAML::Node* ls = m.find("line_sensors")) {
    const MapView s(c, *ls, m.path("line_sensors"),
                    {"count", "spacing_m", "forward_m", "spot_radius_m", "noise", "white_reading",
                     "dark_reading"});
    s.opt("count", r.line_sensors.count);
    s.opt("spacing_m", r.line_sensors.spacing_m);
    s.opt("forward_m", r.line_sensors.forward_m);
    s.opt("spot_radius_m", r.line_sensors.spot_radius_m);
    s.opt("noise", r.line_sensors.noise);
    s.opt("white_reading", r.line_sensors.white_reading);
    s.opt("dark_reading", r.line_sensors.dark_reading);
  }
  if (const YAML::Node* sh = m.find("shooter")) {
    const MapView s(c, *sh, m.path("shooter"),
                    {"magazine", "range_m", "dispersion_deg", "cooldown_s", "muzzle_forward_m",
                     "muzzle_height_m"});
    s.opt("magazine", r.shooter.magazine);
    s.opt("range_m", r.shooter.range_m);
    s.opt("dispersion_deg", r.shooter.dispersion_deg);
    s.opt("cooldown_s", r.shooter.cooldown_s);
    s.opt("muzzle_forward_m", r.shooter.muzzle_forward_m);
    s.opt("muzzle_height_m", r.shooter.muzzle_height_m);
  }
}

void read_rules(Ctx& c, const YAML::Node& n, Rules& r) {
  const MapView m(c, n, "rules", {"criminal_down", "hostage_safe", "hostage_harmed",
                                  "wall_collision", "per_second_left", "time_limit_s"});
  m.opt("criminal_down", r.criminal_down);
  m.opt("hostage_safe", r.hostage_safe);
  m.opt("hostage_harmed", r.hostage_harmed);
  m.opt("wall_collision", r.wall_collision);
  m.opt("per_second_left", r.per_second_left);
  m.opt("time_limit_s", r.time_limit_s);
}

const char* kWallExpected = "a wall: west, east, south or north";

Door read_door(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView m(c, n, path, {"wall", "offset_m", "width_m"});
  Door d;
  d.wall = read_enum(c, m.require("wall", kWallExpected), m.path("wall"), kWallNames);
  d.offset_m = read_double(c, m.require("offset_m", "the door centre's position along the wall [m]"),
                           m.path("offset_m"));
  m.opt("width_m", d.width_m);
  return d;
}

const YAML::Node& require_list(Ctx& c, const YAML::Node& n, const std::string& path,
                               const std::string& expected) {
  c.marks.emplace(path, n.Mark());
  if (!n.IsSequence()) fail(c, n.Mark(), path, "expected " + expected + ", got " + describe(n));
  return n;
}

Room read_room(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView m(c, n, path, {"origin", "size", "entrance", "exit", "line", "targets", "patches"});
  Room room;
  room.origin_m = read_point(c, m.require("origin", "the south-west corner [x, y] in m"),
                             m.path("origin"), "the south-west corner [x, y] in m");
  room.size_m = read_point(c, m.require("size", "the room's extent [w, d] in m"), m.path("size"),
                           "the room's extent [w, d] in m");
  room.entrance = read_door(c, m.require("entrance", "a door map {wall, offset_m, width_m}"),
                            m.path("entrance"));
  room.exit = read_door(c, m.require("exit", "a door map {wall, offset_m, width_m}"), m.path("exit"));

  const std::string lp = m.path("line");
  const YAML::Node& line = require_list(c, m.require("line", "a list of points [[x, y], ...]"), lp,
                                        "a list of points [[x, y], ...]");
  for (size_t i = 0; i < line.size(); ++i)
    room.line_m.push_back(read_point(c, line[i], index(lp, i), "a line point [x, y] in m"));

  const std::string tp = m.path("targets");
  const YAML::Node& targets =
      require_list(c, m.require("targets", "a list of targets [{kind, at}, ...]"), tp,
                   "a list of targets [{kind, at}, ...]");
  for (size_t i = 0; i < targets.size(); ++i) {
    const std::string p = index(tp, i);
    const MapView t(c, targets[i], p, {"kind", "at"});
    Target target;
    target.kind = read_enum(c, t.require("kind", "criminal or hostage"), t.path("kind"), kTargetNames);
    target.position_m = read_point(c, t.require("at", "the cylinder's centre [x, y] in m"),
                                   t.path("at"), "the cylinder's centre [x, y] in m");
    room.targets.push_back(target);
  }

  if (const YAML::Node* patches = m.find("patches")) {
    const std::string pp = m.path("patches");
    require_list(c, *patches, pp, "a list of wall patches");
    for (size_t i = 0; i < patches->size(); ++i) {
      const std::string p = index(pp, i);
      const MapView w(c, (*patches)[i], p,
                      {"kind", "wall", "offset_m", "centre_z_m", "width_m", "height_m"});
      WallPatch patch;
      patch.kind = read_enum(c, w.require("kind", "red_patch, green_patch or red_light"),
                             w.path("kind"), kPatchNames);
      patch.wall = read_enum(c, w.require("wall", kWallExpected), w.path("wall"), kWallNames);
      patch.offset_m = read_double(c, w.require("offset_m", "the patch centre's position along the wall [m]"),
                                   w.path("offset_m"));
      w.opt("centre_z_m", patch.centre_z_m);
      w.opt("width_m", patch.width_m);
      w.opt("height_m", patch.height_m);
      room.patches.push_back(patch);
    }
  }
  return room;
}

Arena read_arena(Ctx& c, const YAML::Node& root) {
  if (!root.IsDefined() || root.IsNull())
    throw InputError(c.source + (c.blank ? ": the file is empty" : ": the file holds no YAML value") + ", expected a YAML map starting with 'robocop_arena: " +
                     std::to_string(kArenaFormatVersion) + "' and a 'rooms' list");
  if (!root.IsMap())
    fail(c, root.Mark(), "", "expected a YAML map at the top level (with robocop_arena and rooms), got " +
                                 describe(root));
  const MapView m(c, root, "", {"robocop_arena", "name", "seed", "geometry", "lighting", "camera",
                                "robot", "rules", "rooms"});
  const std::string version_expected =
      "the format version 'robocop_arena: " + std::to_string(kArenaFormatVersion) + "'";
  const YAML::Node& version = m.require("robocop_arena", version_expected);
  if (read_integer(c, version, "robocop_arena", 0, std::numeric_limits<int>::max()) != kArenaFormatVersion)
    fail(c, version.Mark(), "robocop_arena",
         "unsupported format version " + version.Scalar() + ", expected " + std::to_string(kArenaFormatVersion));

  Arena a;
  if (const YAML::Node* n = m.find("name")) a.name = read_string(c, *n, "name");
  if (const YAML::Node* n = m.find("seed")) a.seed = read_u64(c, *n, "seed");
  if (const YAML::Node* n = m.find("geometry")) read_geometry(c, *n, a);
  if (const YAML::Node* n = m.find("lighting")) read_lighting(c, *n, a.lighting);
  if (const YAML::Node* n = m.find("camera")) read_camera(c, *n, a.robot.camera);
  if (const YAML::Node* n = m.find("robot")) read_robot(c, *n, a.robot);
  if (const YAML::Node* n = m.find("rules")) read_rules(c, *n, a.rules);
  const YAML::Node& rooms = require_list(c, m.require("rooms", "a list of 1 to 8 rooms"), "rooms",
                                         "a list of 1 to 8 rooms");
  for (size_t i = 0; i < rooms.size(); ++i) a.rooms.push_back(read_room(c, rooms[i], index("rooms", i)));
  return a;
}

// Position of the closest recorded ancestor of `path` ("rooms[1].line[0]" ->
// "rooms[1].line" -> "rooms[1]" -> "rooms").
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

bool is_blank(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t first = line.find_first_not_of(" \t\r");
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
    if (!line.empty() && line.back() == '\r') line.pop_back();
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

// ---------------------------------------------------------------- writing

std::string num(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc()) throw std::runtime_error("cannot format a number");
  return std::string(buf, ptr);
}
std::string point(Vec2 p) {
  std::string s(1, '[');  // built by appending: GCC 12 warns (-Wrestrict) on "[" + std::string
  s += num(p.x);
  s += ", ";
  s += num(p.y);
  s += ']';
  return s;
}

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

std::string door(const Door& d) {
  return std::string("{wall: ") + to_string(d.wall) + ", offset_m: " + num(d.offset_m) +
         ", width_m: " + num(d.width_m) + "}";
}

}  // namespace

Arena parse_arena_yaml(const std::string& text, const std::string& source_name) {
  Ctx c{source_name, {}, is_blank(text)};
  if (const int line = second_document_line(text))
    throw InputError(source_name + ":" + std::to_string(line) +
                     ":1: a second YAML document, expected one arena per file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(where(source_name, e.mark) + ": YAML syntax error: " + e.msg + ", expected a YAML map (docs/arena.md)");
  }
  Arena arena;
  try {
    arena = read_arena(c, root);
  } catch (const YAML::Exception& e) {  // should not happen; keep it an input error with a position
    throw InputError(where(source_name, e.mark) + ": " + e.msg);
  }
  if (const auto issue = find_arena_issue(arena))
    throw InputError(where(source_name, mark_for(c, issue->path)) + ": " + issue->path + ": " +
                     issue->message);
  return arena;
}

Arena load_arena_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the arena file (" + std::generic_category().message(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the arena file");
  return parse_arena_yaml(text.str(), path);
}

std::string arena_to_yaml(const Arena& a) {
  std::ostringstream o;
  o << "# robocop arena file (format reference: docs/arena.md). Units: m, s, deg.\n";
  o << "robocop_arena: " << kArenaFormatVersion << "\n";
  o << "name: " << quoted(a.name) << "\n";
  o << "seed: " << a.seed << "\n";
  o << "geometry:\n"
    << "  wall_height_m: " << num(a.wall_height_m) << "\n"
    << "  line_width_m: " << num(a.line_width_m) << "\n"
    << "  line_corner_radius_m: " << num(a.line_corner_radius_m) << "\n"
    << "  target_diameter_m: " << num(a.target_diameter_m) << "\n"
    << "  target_height_m: " << num(a.target_height_m) << "\n"
    << "  door_frame_m: " << num(a.door_frame_m) << "\n";
  const Lighting& l = a.lighting;
  o << "lighting:\n"
    << "  ambient: " << num(l.ambient) << "\n"
    << "  headlight_intensity: " << num(l.headlight_intensity) << "\n"
    << "  headlight_half_angle_deg: " << num(l.headlight_half_angle_deg) << "\n"
    << "  read_noise_dn: " << num(l.read_noise_dn) << "\n"
    << "  shot_noise_gain: " << num(l.shot_noise_gain) << "\n"
    << "  colour_cast: [" << num(l.colour_cast[0]) << ", " << num(l.colour_cast[1]) << ", "
    << num(l.colour_cast[2]) << "]  # B, G, R gains\n"
    << "  vignetting: " << num(l.vignetting) << "\n";
  const robot::CameraParams& cam = a.robot.camera;
  o << "camera:\n"
    << "  width_px: " << cam.width_px << "\n"
    << "  height_px: " << cam.height_px << "\n"
    << "  hfov_deg: " << num(cam.hfov_deg) << "\n"
    << "  height_m: " << num(cam.height_m) << "\n"
    << "  tilt_deg: " << num(cam.tilt_deg) << "\n"
    << "  forward_m: " << num(cam.forward_m) << "\n"
    << "  rate_hz: " << num(cam.rate_hz) << "\n"
    << "  stereo: " << (cam.stereo ? "true" : "false") << "\n"
    << "  baseline_m: " << num(cam.baseline_m) << "\n";
  const robot::RobotDescription& r = a.robot;
  o << "robot:\n"
    << "  wheel_radius_m: " << num(r.wheel_radius_m) << "\n"
    << "  wheel_separation_m: " << num(r.wheel_separation_m) << "\n"
    << "  max_wheel_speed_radps: " << num(r.max_wheel_speed_radps) << "\n"
    << "  motor_time_constant_s: " << num(r.motor_time_constant_s) << "\n"
    << "  slip_noise: " << num(r.slip_noise) << "\n"
    << "  length_m: " << num(r.length_m) << "\n"
    << "  width_m: " << num(r.width_m) << "\n"
    << "  tackle_speed_mps: " << num(r.tackle_speed_mps) << "\n"
    << "  line_sensors:\n"
    << "    count: " << r.line_sensors.count << "\n"
    << "    spacing_m: " << num(r.line_sensors.spacing_m) << "\n"
    << "    forward_m: " << num(r.line_sensors.forward_m) << "\n"
    << "    spot_radius_m: " << num(r.line_sensors.spot_radius_m) << "\n"
    << "    noise: " << num(r.line_sensors.noise) << "\n"
    << "    white_reading: " << num(r.line_sensors.white_reading) << "\n"
    << "    dark_reading: " << num(r.line_sensors.dark_reading) << "\n"
    << "  shooter:\n"
    << "    magazine: " << r.shooter.magazine << "\n"
    << "    range_m: " << num(r.shooter.range_m) << "\n"
    << "    dispersion_deg: " << num(r.shooter.dispersion_deg) << "\n"
    << "    cooldown_s: " << num(r.shooter.cooldown_s) << "\n"
    << "    muzzle_forward_m: " << num(r.shooter.muzzle_forward_m) << "\n"
    << "    muzzle_height_m: " << num(r.shooter.muzzle_height_m) << "\n";
  const Rules& ru = a.rules;
  o << "rules:\n"
    << "  criminal_down: " << ru.criminal_down << "\n"
    << "  hostage_safe: " << ru.hostage_safe << "\n"
    << "  hostage_harmed: " << ru.hostage_harmed << "\n"
    << "  wall_collision: " << ru.wall_collision << "\n"
    << "  per_second_left: " << ru.per_second_left << "\n"
    << "  time_limit_s: " << num(ru.time_limit_s) << "\n";
  o << "rooms:" << (a.rooms.empty() ? " []" : "") << "\n";
  for (size_t i = 0; i < a.rooms.size(); ++i) {
    const Room& room = a.rooms[i];
    o << "  - # room " << i << "\n"
      << "    origin: " << point(room.origin_m) << "\n"
      << "    size: " << point(room.size_m) << "\n"
      << "    entrance: " << door(room.entrance) << "\n"
      << "    exit: " << door(room.exit) << "\n"
      << "    line:" << (room.line_m.empty() ? " []" : "") << "\n";
    for (const Vec2& p : room.line_m) o << "      - " << point(p) << "\n";
    o << "    targets:" << (room.targets.empty() ? " []" : "") << "\n";
    for (const Target& t : room.targets)
      o << "      - {kind: " << to_string(t.kind) << ", at: " << point(t.position_m) << "}\n";
    o << "    patches:" << (room.patches.empty() ? " []" : "") << "\n";
    for (const WallPatch& p : room.patches)
      o << "      - {kind: " << to_string(p.kind) << ", wall: " << to_string(p.wall)
        << ", offset_m: " << num(p.offset_m) << ", centre_z_m: " << num(p.centre_z_m)
        << ", width_m: " << num(p.width_m) << ", height_m: " << num(p.height_m) << "}\n";
  }
  return o.str();
}

void save_arena_file(const Arena& arena, const std::string& path) {
  write_file_atomically(path, arena_to_yaml(arena));
}

}  // namespace robocop::sim
