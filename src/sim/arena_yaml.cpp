#include "sim/arena_yaml.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/errors.h"
#include "config/atomic_file.h"
#include "config/robot_file.h"
#include "config/robot_schema.h"
#include "config/yaml_strict.h"
#include "sim/arena_schema.h"
#include "sim/arena_validate.h"
#include "sim/paints.h"

namespace robocop::sim {

namespace {

using config::Ctx;
using config::MapView;
using config::fail;
using config::index;

constexpr std::array<std::pair<const char*, WallSide>, 4> kWallNames{{
    {"west", WallSide::West}, {"east", WallSide::East}, {"south", WallSide::South}, {"north", WallSide::North}}};
constexpr std::array<std::pair<const char*, TargetKind>, 2> kTargetNames{{
    {"criminal", TargetKind::Criminal}, {"hostage", TargetKind::Hostage}}};
constexpr std::array<std::pair<const char*, PatchKind>, 3> kPatchNames{{
    {"red_patch", PatchKind::RedPatch}, {"green_patch", PatchKind::GreenPatch}, {"red_light", PatchKind::RedLight}}};

const char* kWallExpected = "a wall: west, east, south or north";
const char* kHint = "a YAML map (docs/arena.md)";

// A section map read through its field table.
template <class S>
void read_section(Ctx& c, const YAML::Node& n, const std::string& path, S& out,
                  std::span<const config::Field<S>> fields) {
  config::read_fields(MapView(c, n, path, config::keys_of(fields)), out, fields);
}

Door read_door(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView m(c, n, path, config::keys_of(door_fields(), {"wall"}));
  Door d;
  d.wall = config::read_enum(c, m.require("wall", kWallExpected), m.path("wall"), kWallNames);
  m.require("offset_m", "the door centre's position along the wall [m]");
  config::read_fields(m, d, door_fields());
  return d;
}

Target read_target(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView t(c, n, path, {"kind", "at", "glossy"});
  Target target;
  target.kind = config::read_enum(c, t.require("kind", "criminal or hostage"), t.path("kind"), kTargetNames);
  target.position_m = config::read_point(c, t.require("at", "the cylinder's centre [x, y] in m"), t.path("at"),
                                         "the cylinder's centre [x, y] in m");
  if (const YAML::Node* g = t.find("glossy")) target.glossy = config::read_bool(c, *g, t.path("glossy"));
  return target;
}

WallPatch read_patch(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView w(c, n, path, config::keys_of(patch_fields(), {"kind", "wall"}));
  WallPatch patch;
  patch.kind = config::read_enum(c, w.require("kind", "red_patch, green_patch or red_light"), w.path("kind"), kPatchNames);
  patch.wall = config::read_enum(c, w.require("wall", kWallExpected), w.path("wall"), kWallNames);
  w.require("offset_m", "the patch centre's position along the wall [m]");
  config::read_fields(w, patch, patch_fields());
  return patch;
}

// Each element of the list under `key` (required unless `optional`), read by `one`.
template <class T, class F>
std::vector<T> read_list(const MapView& m, const char* key, const std::string& expected, bool optional, F one) {
  std::vector<T> out;
  const YAML::Node* n = optional ? m.find(key) : &m.require(key, expected);
  if (!n) return out;
  const std::string p = m.path(key);
  config::require_list(m.ctx(), *n, p, expected);
  for (size_t i = 0; i < n->size(); ++i) out.push_back(one((*n)[i], index(p, i)));
  return out;
}

Room read_room(Ctx& c, const YAML::Node& n, const std::string& path) {
  const MapView m(c, n, path, {"origin", "size", "entrance", "exit", "line", "targets", "patches"});
  Room room;
  const char* origin = "the south-west corner [x, y] in m";
  const char* size = "the room's extent [w, d] in m";
  room.origin_m = config::read_point(c, m.require("origin", origin), m.path("origin"), origin);
  room.size_m = config::read_point(c, m.require("size", size), m.path("size"), size);
  const char* door = "a door map {wall, offset_m, width_m}";
  room.entrance = read_door(c, m.require("entrance", door), m.path("entrance"));
  room.exit = read_door(c, m.require("exit", door), m.path("exit"));
  room.line_m = read_list<Vec2>(m, "line", "a list of points [[x, y], ...]", false, [&](const YAML::Node& p, const std::string& at) {
    return config::read_point(c, p, at, "a line point [x, y] in m");
  });
  room.targets = read_list<Target>(m, "targets", "a list of targets [{kind, at}, ...]", false,
                                   [&](const YAML::Node& t, const std::string& at) { return read_target(c, t, at); });
  room.patches = read_list<WallPatch>(m, "patches", "a list of wall patches", true,
                                      [&](const YAML::Node& p, const std::string& at) { return read_patch(c, p, at); });
  return room;
}

// The robot the arena runs with: `robot_override` if given; otherwise the
// robot file the arena names (relative to the arena's folder) or the built-in
// robot, with the arena's `robot` and `camera` sections laid over it.
void read_robot(Ctx& c, const MapView& m, const ArenaReadOptions& opt, Arena& a) {
  if (const YAML::Node* n = m.find("robot_file")) {
    a.robot_file = config::read_string(c, *n, "robot_file");
    if (!opt.robot_override) {
      const std::filesystem::path file = std::filesystem::path(opt.base_dir) / a.robot_file;
      try {
        a.robot_base = config::load_robot_file(file.string());
      } catch (const InputError& e) {
        fail(c, n->Mark(), "robot_file", e.what());
      }
    }
  }
  if (opt.robot_override) a.robot_base = *opt.robot_override;
  a.robot = a.robot_base;
  robot::RobotDescription overridden = a.robot_base;
  if (const YAML::Node* n = m.find("robot")) config::read_body(MapView(c, *n, "robot", config::body_section_keys()), overridden);
  if (const YAML::Node* n = m.find("camera")) config::read_camera(c, *n, "camera", overridden.camera);
  if (!opt.robot_override) a.robot = overridden;
}

Arena read_arena(Ctx& c, const YAML::Node& root, const ArenaReadOptions& opt) {
  const std::string expected =
      "a YAML map starting with 'robocop_arena: " + std::to_string(kArenaFormatVersion) + "' and a 'rooms' list";
  if (!root.IsDefined() || root.IsNull())
    throw InputError(c.source + (c.blank ? ": the file is empty" : ": the file holds no YAML value") + ", expected " +
                     expected);
  if (!root.IsMap())
    fail(c, root.Mark(), "", "expected a YAML map at the top level (with robocop_arena and rooms), got " +
                                 config::describe(root));
  const MapView m(c, root, "", {"robocop_arena", "name", "seed", "robot_file", "geometry", "lighting", "paints",
                                "camera", "robot", "rules", "rooms"});
  config::check_version(m, "robocop_arena", kArenaFormatVersion);
  Arena a;
  if (const YAML::Node* n = m.find("name")) a.name = config::read_string(c, *n, "name");
  if (const YAML::Node* n = m.find("seed")) a.seed = config::read_u64(c, *n, "seed");
  if (const YAML::Node* n = m.find("geometry")) read_section(c, *n, "geometry", a, geometry_fields());
  if (const YAML::Node* n = m.find("lighting")) read_section(c, *n, "lighting", a.lighting, lighting_fields());
  if (const YAML::Node* n = m.find("paints")) read_section(c, *n, "paints", a.paints, paints_fields());
  read_robot(c, m, opt, a);
  if (const YAML::Node* n = m.find("rules")) read_section(c, *n, "rules", a.rules, rules_fields());
  const char* rooms = "a list of 1 to 8 rooms";
  const YAML::Node& list = config::require_list(c, m.require("rooms", rooms), "rooms", rooms);
  for (size_t i = 0; i < list.size(); ++i) a.rooms.push_back(read_room(c, list[i], index("rooms", i)));
  return a;
}

std::string door(const Door& d) {
  return config::concat({"{wall: ", to_string(d.wall), ", offset_m: ", config::num(d.offset_m),
                         ", width_m: ", config::num(d.width_m), "}"});
}

void write_room(std::ostringstream& o, const Room& room, size_t i) {
  using config::point;
  o << "  - # room " << i << "\n"
    << "    origin: " << point(room.origin_m) << "\n"
    << "    size: " << point(room.size_m) << "\n"
    << "    entrance: " << door(room.entrance) << "\n"
    << "    exit: " << door(room.exit) << "\n"
    << "    line:" << (room.line_m.empty() ? " []" : "") << "\n";
  for (const Vec2& p : room.line_m) o << "      - " << point(p) << "\n";
  o << "    targets:" << (room.targets.empty() ? " []" : "") << "\n";
  for (const Target& t : room.targets) o << "      - {kind: " << to_string(t.kind) << ", at: " << point(t.position_m)
                                           << (t.glossy ? ", glossy: true" : "") << "}\n";
  o << "    patches:" << (room.patches.empty() ? " []" : "") << "\n";
  for (const WallPatch& p : room.patches)
    o << "      - {kind: " << to_string(p.kind) << ", wall: " << to_string(p.wall)
      << ", offset_m: " << config::num(p.offset_m) << ", centre_z_m: " << config::num(p.centre_z_m)
      << ", width_m: " << config::num(p.width_m) << ", height_m: " << config::num(p.height_m) << "}\n";
}

}  // namespace

Arena parse_arena_yaml(const std::string& text, const std::string& source_name, const ArenaReadOptions& options) {
  if (text.size() > kMaxArenaFileBytes)
    throw InputError(source_name + ": " + std::to_string(text.size()) + " bytes, expected an arena file of at most " +
                     std::to_string(kMaxArenaFileBytes));
  config::Document d = config::load_document(text, source_name, "arena", kHint);
  Arena arena;
  try {
    arena = read_arena(d.ctx, d.root, options);
  } catch (const YAML::Exception& e) {  // should not happen; keep it an input error with a position
    throw InputError(config::where(source_name, e.mark) + ": " + e.msg);
  }
  if (const auto issue = find_arena_issue(arena))
    throw InputError(config::where(source_name, config::mark_for(d.ctx, issue->path)) + ": " + issue->path + ": " +
                     issue->message);
  return arena;
}

Arena load_arena_file(const std::string& path, const robot::RobotDescription* robot_override) {
  ArenaReadOptions options;
  options.robot_override = robot_override;
  options.base_dir = std::filesystem::path(path).parent_path().string();
  return parse_arena_yaml(config::read_text_file(path, "arena", kMaxArenaFileBytes), path, options);
}

// "criminal looks sRGB #dd5550 (hue 2 deg, saturation 0.64, value 0.87)": the paint as a colour picker shows it.
std::string paint_comment(const char* name, const std::array<double, 3>& albedo_bgr) {
  const PaintLook look = paint_look(albedo_bgr);
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s looks sRGB %s (hue %.0f deg, saturation %.2f, value %.2f)", name,
                look.hex.c_str(), look.hue_deg, look.saturation, look.value);
  return buf;
}

std::string arena_to_yaml(const Arena& a) {
  std::ostringstream o;
  o << "# robocop arena file (format reference: docs/arena.md). Units: m, s, deg.\n";
  o << "robocop_arena: " << kArenaFormatVersion << "\n";
  o << "name: " << config::quoted(a.name) << "\n";
  o << "seed: " << a.seed << "\n";
  if (!a.robot_file.empty()) o << "robot_file: " << config::quoted(a.robot_file) << "\n";
  o << "geometry:\n" << config::write_fields(2, a, geometry_fields());
  o << "lighting:\n" << config::write_fields(2, a.lighting, lighting_fields());
  o << "paints:  # " << paint_comment("criminal", a.paints.criminal) << ", " << paint_comment("hostage", a.paints.hostage)
    << "\n" << config::write_fields(2, a.paints, paints_fields());
  const std::string camera = config::write_fields(2, a.robot.camera, config::camera_fields(), &a.robot_base.camera);
  if (!camera.empty()) o << "camera:  # over the robot's camera\n" << camera;
  const std::string body = config::write_body(2, a.robot, &a.robot_base);
  if (!body.empty()) o << "robot:  # over the robot\n" << body;
  o << "rules:\n" << config::write_fields(2, a.rules, rules_fields());
  o << "rooms:" << (a.rooms.empty() ? " []" : "") << "\n";
  for (size_t i = 0; i < a.rooms.size(); ++i) write_room(o, a.rooms[i], i);
  return o.str();
}

void save_arena_file(const Arena& arena, const std::string& path) {
  config::write_file_atomically(path, arena_to_yaml(arena));
}

}  // namespace robocop::sim
