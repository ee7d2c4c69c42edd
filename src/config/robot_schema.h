// The robot description's schema, written once: the field tables of the
// robot's body, camera, line sensors, shooter and course sections, with their
// ranges, units and meanings. The robot file (robot_file.h) and the arena
// file's `robot` and `camera` override sections (sim/arena_yaml.h) both read,
// check, write and document the robot through these tables.
//
// Key paths: the robot file has the body keys at its top level and the
// sections `camera`, `line_sensors`, `shooter`, `course`; an arena file has
// the body keys, `line_sensors` and `shooter` under `robot` and the camera
// under `camera`. The check functions take these prefixes.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "config/schema.h"
#include "robot/description.h"

namespace robocop::config {

std::span<const Field<robot::RobotDescription>> robot_body_fields();
std::span<const Field<robot::CameraParams>> camera_fields();
std::span<const Field<robot::LineSensorParams>> line_sensor_fields();
std::span<const Field<robot::ShooterParams>> shooter_fields();
std::span<const Field<robot::CourseSpec>> course_fields();

// The body keys plus the `line_sensors` and `shooter` sub-maps of `m` (which
// must have been opened with body_section_keys() among its keys).
std::vector<std::string> body_section_keys(std::vector<std::string> extra = {});
void read_body(const MapView& m, robot::RobotDescription& r);
void read_camera(Ctx& c, const YAML::Node& n, const std::string& path, robot::CameraParams& cam);
void read_course(Ctx& c, const YAML::Node& n, const std::string& path, robot::CourseSpec& course);

// The first value out of its range (or the line sensors' white reading not
// above the dark one), with its key path under `body` ("" or "robot") and
// `camera` ("camera").
std::optional<Issue> check_camera(const robot::CameraParams& cam, const std::string& camera);
std::optional<Issue> check_body(const robot::RobotDescription& r, const std::string& body);
std::optional<Issue> check_course(const robot::CourseSpec& c, const std::string& course);

// Body, line sensors and shooter at `indent` (only what differs from `base`
// if given; a sub-map with nothing to write is left out).
std::string write_body(int indent, const robot::RobotDescription& r, const robot::RobotDescription* base = nullptr);

// Every field of the description (name, body, camera, sensors, shooter, course).
bool robots_equal(const robot::RobotDescription& a, const robot::RobotDescription& b);

}  // namespace robocop::config
