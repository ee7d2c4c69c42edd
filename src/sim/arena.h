// The arena model: a chain of rooms joined by doors, a white line on a dark
// floor from each room's entrance door to its exit door, red (criminal) and
// green (hostage) cylinders, optional distractors on the walls, the lighting
// and the scoring rules, and the robot that runs in it (robot/description.h).
//
// This is plain data. Every field has a documented default (docs/arena.md,
// docs/rules.md); arena_yaml.h reads and writes it, arena_validate.h checks it,
// arena_geometry.h derives walls, doors and the dense line from it.
// Units: metres, seconds, degrees where the name says _deg; world frame x east,
// y north, z up.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "robot/description.h"

namespace robocop::sim {

enum class WallSide { West, East, South, North };

// A door is an opening in one wall of a room. `offset_m` is the position of the
// opening's centre along that wall, measured from the wall's lower-left end
// (the end with the smaller x for south/north walls, smaller y for west/east).
struct Door {
  WallSide wall = WallSide::West;
  double offset_m = 0.75;
  double width_m = 0.45;
};

enum class TargetKind { Criminal, Hostage };

struct Target {
  TargetKind kind = TargetKind::Criminal;
  Vec2 position_m;  // centre of the cylinder's base, world frame
  bool glossy = false;  // shiny plastic: a specular highlight under the headlight (Lighting::specular)
};

enum class PatchKind { RedPatch, GreenPatch, RedLight };

// A flat distractor on a wall: a painted rectangle (red or green) or a small
// emissive red light, seen by the camera but not a target.
struct WallPatch {
  PatchKind kind = PatchKind::RedPatch;
  WallSide wall = WallSide::North;
  double offset_m = 1.0;    // centre along the wall, as for Door::offset_m
  double centre_z_m = 0.15; // centre height above the floor
  double width_m = 0.10;
  double height_m = 0.10;
};

struct Room {
  Vec2 origin_m;                  // south-west corner
  Vec2 size_m{2.0, 1.5};          // extent along x and y
  Door entrance;
  Door exit;
  // Control points of the line, from the entrance door's centre to the exit
  // door's centre; corners are rounded with Arena::line_corner_radius_m.
  std::vector<Vec2> line_m;
  std::vector<Target> targets;
  std::vector<WallPatch> patches;
};

struct Lighting {
  double ambient = 0.10;               // 0 pitch dark .. 1 lit
  double headlight_intensity = 0.6;    // irradiance on axis at 1 m (lit = 1)
  double headlight_half_angle_deg = 35.0;
  double read_noise_dn = 2.0;          // sigma of read noise [8-bit levels]
  double shot_noise_gain = 0.6;        // shot-noise variance per level [DN]
  std::array<double, 3> colour_cast{1.0, 1.0, 1.0};  // per-channel gain, B G R
  double vignetting = 0.0;             // relative fall-off at the image corner, 0..1
  // Blinn-Phong highlights of the headlight (it sits at the camera, so the
  // half vector is the view direction): a glossy cylinder adds
  // specular · headlight irradiance · cos^shininess, uncoloured, to its diffuse
  // shading; the floor adds floor_sheen · the same with floor_shininess.
  double specular = 0.6;               // glossy cylinders' highlight strength (of a white albedo)
  double shininess = 30.0;             // Blinn-Phong exponent of the cylinders' highlight
  double floor_sheen = 0.0;            // the floor's highlight strength (0: a matte floor)
  double floor_shininess = 6.0;        // Blinn-Phong exponent of the floor's sheen
};

// The cylinders' paints, as linear reflectances (albedo) B, G, R in [0, 1]:
// what a colour picker shows is the sRGB encoding of these (docs/arena.md).
// The wall patches are painted with the same paints.
struct Paints {
  std::array<double, 3> criminal{0.08, 0.09, 0.72};
  std::array<double, 3> hostage{0.12, 0.58, 0.14};
};

struct Rules {
  int criminal_down = 100;
  int hostage_safe = 50;
  int hostage_harmed = -200;
  int wall_collision = -10;
  int per_second_left = 1;
  double time_limit_s = 300.0;
};

struct Arena {
  std::string name = "arena";
  std::uint64_t seed = 0;              // the generator's seed, if generated
  double wall_height_m = 0.30;
  double line_width_m = 0.025;
  double line_corner_radius_m = 0.15;
  double target_diameter_m = 0.10;
  double target_height_m = 0.25;
  double door_frame_m = 0.08;          // painted door-colour frame beside each opening
  std::vector<Room> rooms;
  Lighting lighting;
  Paints paints;
  // The robot this arena is run with: the built-in robot, or the robot file
  // the arena names (`robot_file`), with the arena's `robot` and `camera`
  // sections laid over it; `robot_base` is that robot before the overrides
  // (the writer writes only what differs from it). The simulator tells the
  // robot the course's sizes from `geometry` (robot_as_run below).
  robot::RobotDescription robot;
  std::string robot_file;              // as written in the file ("" = the built-in robot)
  robot::RobotDescription robot_base;
  Rules rules;
};

// The robot as the simulator runs it in `arena`: arena.robot, told the
// course's sizes (cylinders, walls) from the arena's geometry, as a team is
// told them by the competition's rules.
robot::RobotDescription robot_as_run(const Arena& arena);

const char* to_string(WallSide side);
const char* to_string(TargetKind kind);
const char* to_string(PatchKind kind);

}  // namespace robocop::sim
