// Building the mission controller for an arena's robot: its camera model, the
// chosen line follower and colour model. Used by `robocop sim`, `robocop eval`
// and the tests, so they all drive the same brain.
#pragma once

#include <memory>
#include <string>

#include "control/line_following.h"
#include "control/mission.h"
#include "sim/arena.h"
#include "vision/camera_model.h"

namespace robocop::control {

struct MissionSettings {
  std::string line = "sensors";  // sensors (LDRs, the default), camera (fitted line), tutorial (4-group), door (no line)
  std::string model = "chroma";  // chroma, tutorial (BGR +- 10 box)
  bool tackle = false;
  bool trace = false;            // one line per decision on stderr (MissionParams::trace)
};

// The robot's published camera geometry (not ground truth: the robot's spec).
vision::CameraModel camera_model_of(const sim::Arena& arena);

// Throws std::invalid_argument naming the unknown follower or model.
std::unique_ptr<LineFollower> make_line_follower(const std::string& line, const sim::Arena& arena);
std::unique_ptr<MissionController> make_mission_controller(const sim::Arena& arena, const MissionSettings& settings,
                                                           MissionParams params = {}, InterlockParams interlock = {});

}  // namespace robocop::control
