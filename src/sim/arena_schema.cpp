#include "sim/arena_schema.h"

#include "config/robot_schema.h"

namespace robocop::sim {

namespace {

using config::at_least;
using config::closed;
using config::Field;
using config::open;
using config::positive;

// Scores are bounded so that no run's total can overflow an int: at most 32
// cylinders at kMaxPoints, kMaxTimeLimit_s at kMaxPointsPerSecond, and a
// collision at most every other physics tick (72,000 in 1200 s at 120 Hz) at
// kMaxPointsPerCollision stay below 10^8.
constexpr double kMaxPoints = 100000.0;
constexpr double kMaxPointsPerSecond = 1000.0;
constexpr double kMaxPointsPerCollision = 1000.0;
// 20 minutes: four times the default run, and a bound on the work a valid
// file can ask of the simulator (144,000 physics ticks).
constexpr double kMaxTimeLimit_s = 1200.0;
constexpr double kMaxRoomSize_m = 10.0;

const Field<Arena> kGeometry[] = {
    {"wall_height_m", &Arena::wall_height_m, positive(2.0), "m", "height of every wall"},
    {"line_width_m", &Arena::line_width_m, positive(0.2), "m", "width of the painted line"},
    {"line_corner_radius_m", &Arena::line_corner_radius_m, closed(0.0, 1.0), "m", "every corner of the line is rounded with this radius"},
    {"target_diameter_m", &Arena::target_diameter_m, positive(0.5), "m", "diameter of every cylinder"},
    {"target_height_m", &Arena::target_height_m, positive(2.0), "m", "height of every cylinder"},
    {"door_frame_m", &Arena::door_frame_m, closed(0.0, 0.5), "m", "door-coloured strip of wall on each side of an opening"},
};

const Field<Lighting> kLighting[] = {
    {"ambient", &Lighting::ambient, closed(0.0, 1.0), "", "0 pitch dark, 1 fully lit"},
    {"headlight_intensity", &Lighting::headlight_intensity, at_least(0.0), "", "irradiance on the axis at 1 m (lit = 1)"},
    {"headlight_half_angle_deg", &Lighting::headlight_half_angle_deg, open(0.0, 90.0), "deg", "half-angle of the headlight's cone"},
    {"read_noise_dn", &Lighting::read_noise_dn, at_least(0.0), "DN", "sigma of the camera's read noise in 8-bit levels"},
    {"shot_noise_gain", &Lighting::shot_noise_gain, at_least(0.0), "", "shot-noise variance per level"},
    {"colour_cast", &Lighting::colour_cast, closed(0.0, 4.0), "", "per-channel gain, B G R"},
    {"vignetting", &Lighting::vignetting, closed(0.0, 1.0), "", "relative fall-off at the image corner"},
    {"specular", &Lighting::specular, closed(0.0, 4.0), "", "glossy cylinders' highlight strength (Blinn-Phong, of a white albedo)"},
    {"shininess", &Lighting::shininess, closed(1.0, 1000.0), "", "Blinn-Phong exponent of the cylinders' highlight (higher: narrower)"},
    {"floor_sheen", &Lighting::floor_sheen, closed(0.0, 4.0), "", "the floor's highlight under the headlight (0: matte)"},
    {"floor_shininess", &Lighting::floor_shininess, closed(1.0, 1000.0), "", "Blinn-Phong exponent of the floor's sheen"},
};

const Field<Paints> kPaints[] = {
    {"criminal", &Paints::criminal, closed(0.0, 1.0), "", "the criminals' (and red patches') paint: linear reflectance B G R"},
    {"hostage", &Paints::hostage, closed(0.0, 1.0), "", "the hostages' (and green patches') paint: linear reflectance B G R"},
};

const Field<Rules> kRules[] = {
    {"criminal_down", &Rules::criminal_down, closed(-kMaxPoints, kMaxPoints), "points", "per criminal knocked down"},
    {"hostage_safe", &Rules::hostage_safe, closed(-kMaxPoints, kMaxPoints), "points", "per hostage unharmed at the end"},
    {"hostage_harmed", &Rules::hostage_harmed, closed(-kMaxPoints, kMaxPoints), "points", "per hostage hit or tackled"},
    {"wall_collision", &Rules::wall_collision, closed(-kMaxPointsPerCollision, kMaxPointsPerCollision), "points",
     "per wall collision"},
    {"per_second_left", &Rules::per_second_left, closed(-kMaxPointsPerSecond, kMaxPointsPerSecond), "points",
     "per whole second left, if the run finished"},
    {"time_limit_s", &Rules::time_limit_s, positive(kMaxTimeLimit_s), "s", "the run ends after this"},
};

const Field<Door> kDoor[] = {
    {"offset_m", &Door::offset_m, {}, "m", "required: the opening's centre along its wall (rule 4)"},
    {"width_m", &Door::width_m, positive(kMaxRoomSize_m), "m", "width of the opening"},
};

const Field<WallPatch> kPatch[] = {
    {"offset_m", &WallPatch::offset_m, {}, "m", "required: the patch's centre along its wall (rule 18)"},
    {"centre_z_m", &WallPatch::centre_z_m, {}, "m", "the patch's centre above the floor (rule 18)"},
    {"width_m", &WallPatch::width_m, positive(kMaxRoomSize_m), "m", "along the wall"},
    {"height_m", &WallPatch::height_m, positive(2.0), "m", "up the wall, at most wall_height_m"},
};

}  // namespace

std::span<const Field<Arena>> geometry_fields() { return kGeometry; }
std::span<const Field<Lighting>> lighting_fields() { return kLighting; }
std::span<const Field<Paints>> paints_fields() { return kPaints; }
std::span<const Field<Rules>> rules_fields() { return kRules; }
std::span<const Field<Door>> door_fields() { return kDoor; }
std::span<const Field<WallPatch>> patch_fields() { return kPatch; }

std::string arena_keys_markdown() {
  const Arena a;
  const robot::RobotDescription r;
  std::string out;
  const auto section = [&out](const char* name, const std::string& table) {
    out += config::concat({"<!-- keys:", name, " -->\n", table, "<!-- /keys -->\n"});
  };
  section("geometry", config::keys_table(a, geometry_fields()));
  section("lighting", config::keys_table(a.lighting, lighting_fields()));
  section("paints", config::keys_table(a.paints, paints_fields()));
  section("camera", config::keys_table(r.camera, config::camera_fields()));
  section("robot", config::keys_table(r, config::robot_body_fields()));
  section("robot.line_sensors", config::keys_table(r.line_sensors, config::line_sensor_fields()));
  section("robot.shooter", config::keys_table(r.shooter, config::shooter_fields()));
  section("rules", config::keys_table(a.rules, rules_fields()));
  section("door", config::keys_table(Door{}, door_fields()));
  section("patch", config::keys_table(WallPatch{}, patch_fields()));
  return out;
}

}  // namespace robocop::sim
