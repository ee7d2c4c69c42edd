// Robot description files (`robot.yaml`): YAML text <-> robot::RobotDescription
// (docs/robot.md is the format reference; the keys, ranges and units are the
// tables of robot_schema.h).
//
// The reader is as strict as the arena reader: unknown, duplicate and
// missing keys, wrong types, quoted or non-finite numbers, a second document
// and values out of range are InputErrors that name the file, line, column
// and key path. Every key but `robocop_robot` is optional and takes the
// built-in robot's value (robot::RobotDescription{}). The writer writes every
// key with numbers in their shortest exact form, so reading a written file
// gives back the same description; save_robot_file() writes atomically.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "config/schema.h"
#include "robot/description.h"

namespace robocop::config {

inline constexpr int kRobotFormatVersion = 1;
// The built-in robot's file is about 1 KB; a larger one is refused unread.
inline constexpr std::uintmax_t kMaxRobotFileBytes = 64 * 1024;

robot::RobotDescription parse_robot_yaml(const std::string& text, const std::string& source_name);
robot::RobotDescription load_robot_file(const std::string& path);
std::string robot_to_yaml(const robot::RobotDescription& robot);
// Atomic write (temp file + rename). Throws std::runtime_error on I/O failure.
void save_robot_file(const robot::RobotDescription& robot, const std::string& path);

// The first broken rule of a description, with its key path in the robot
// file's terms ("camera.width_px", "line_sensors.count", "wheel_radius_m").
std::optional<Issue> find_robot_issue(const robot::RobotDescription& robot);

// Every section's keys as Markdown tables (docs/robot.md is tested against it).
std::string robot_keys_markdown();

}  // namespace robocop::config
