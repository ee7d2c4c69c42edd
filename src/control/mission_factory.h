// Building the mission controller for a robot: its camera model, the chosen
// line follower and colour model. Used by `robocop sim`, `robocop eval`, the
// real robot and the tests, so they all drive the same brain.
//
// The followers are one registry (line_followers()): the CLI validates
// `--line` against it, prints its help from it, and eval builds from it.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "control/line_following.h"
#include "control/mission.h"
#include "robot/description.h"
#include "vision/colour_model.h"

namespace robocop::control {

// The mission's choices, with the one set of defaults every caller uses.
struct MissionSettings {
  std::string line = "sensors";  // a name from line_followers()
  std::string model = "chroma";  // a name from vision::colour_models()
  bool tackle = false;           // knock criminals over instead of shooting
  bool trace = false;            // one line per decision on stderr (MissionParams::trace)
  bool operator==(const MissionSettings&) const = default;
};

struct FollowerInfo {
  const char* name;
  const char* help;
  std::unique_ptr<LineFollower> (*make)(const robot::RobotDescription& robot, const MissionParams& mission);
};

std::span<const FollowerInfo> line_followers();
// "camera, tutorial, sensors or door".
std::string line_follower_names();

// Throws std::invalid_argument naming the unknown follower or model.
std::unique_ptr<LineFollower> make_line_follower(const std::string& line, const robot::RobotDescription& robot,
                                                 const MissionParams& mission = {});
std::unique_ptr<MissionController> make_mission_controller(const robot::RobotDescription& robot,
                                                           const MissionSettings& settings,
                                                           MissionParams params = {},
                                                           InterlockParams interlock = {});
// The same mission with a colour set of its own (a calibration's colours
// file, `robocop calibrate`) instead of the model's defaults: the set names
// its model, so settings.model is not used.
std::unique_ptr<MissionController> make_mission_controller(const robot::RobotDescription& robot,
                                                           const MissionSettings& settings,
                                                           const vision::ColourSet& colours,
                                                           MissionParams params = {},
                                                           InterlockParams interlock = {});

}  // namespace robocop::control
