#include "control/mission_factory.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "control/door_follow.h"
#include "control/line_fit.h"
#include "control/line_sensors_follow.h"
#include "control/line_tutorial.h"
#include "vision/camera_model.h"
#include "vision/colour_model.h"

namespace robocop::control {

namespace {

std::unique_ptr<LineFollower> make_camera(const robot::RobotDescription& r, const MissionParams&) {
  FitLineParams p;
  p.camera = vision::camera_model_of(r);
  p.camera_forward_m = r.camera.forward_m;
  return std::make_unique<FitLineFollower>(p);
}

std::unique_ptr<LineFollower> make_tutorial(const robot::RobotDescription&, const MissionParams&) {
  return std::make_unique<TutorialLineFollower>();
}

std::unique_ptr<LineFollower> make_sensors(const robot::RobotDescription&, const MissionParams&) {
  return std::make_unique<SensorLineFollower>(SensorLineParams{});
}

// The mission drives Steer::forward = 1 at cruise_duty and Steer::turn = 1 at
// ±turn_duty on the wheels: the door follower plans with those speeds.
std::unique_ptr<LineFollower> make_door(const robot::RobotDescription& r, const MissionParams& m) {
  DoorFollowParams p;
  p.camera = vision::camera_model_of(r);
  p.cruise_mps = m.cruise_duty * r.max_wheel_speed_radps * r.wheel_radius_m;
  p.turn_rate_radps = 2.0 * m.turn_duty * r.max_wheel_speed_radps * r.wheel_radius_m / r.wheel_separation_m;
  p.robot_half_m = 0.5 * std::max(r.length_m, r.width_m);
  p.map.camera_forward_m = r.camera.forward_m;
  p.wall_height_m = r.course.wall_height_m;
  return std::make_unique<DoorFollower>(p);
}

constexpr FollowerInfo kFollowers[] = {
    {"camera", "a line fitted on the floor in the camera image, PID on offset and heading", make_camera},
    {"tutorial", "the tutorial's 4-group algorithm on the camera image", make_tutorial},
    {"sensors", "the five LED-LDR line sensors, weighted average and PID (default)", make_sensors},
    {"door", "experimental, no line: steers for the exit door by its colour (docs/line_following.md)", make_door},
};

}  // namespace

std::span<const FollowerInfo> line_followers() { return kFollowers; }

std::string line_follower_names() {
  std::string s;
  const auto all = line_followers();
  for (size_t i = 0; i < all.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == all.size() ? " or " : ", ")) + std::string(all[i].name);
  return s;
}

std::unique_ptr<LineFollower> make_line_follower(const std::string& line, const robot::RobotDescription& robot,
                                                 const MissionParams& mission) {
  for (const FollowerInfo& f : line_followers())
    if (line == f.name) return f.make(robot, mission);
  throw std::invalid_argument("unknown line follower '" + line + "', expected " + line_follower_names());
}

std::unique_ptr<MissionController> make_mission_controller(const robot::RobotDescription& robot,
                                                           const MissionSettings& settings,
                                                           MissionParams params, InterlockParams interlock) {
  const auto model = vision::parse_model(settings.model);
  if (!model) throw std::invalid_argument("unknown colour model '" + settings.model + "', expected chroma or tutorial");
  return make_mission_controller(robot, settings, vision::default_colours(*model), params, interlock);
}

std::unique_ptr<MissionController> make_mission_controller(const robot::RobotDescription& robot,
                                                           const MissionSettings& settings,
                                                           const vision::ColourSet& colours, MissionParams params,
                                                           InterlockParams interlock) {
  params.tackle = settings.tackle;
  if (settings.trace) params.trace = stderr;
  interlock.robot_width_m = robot.width_m;
  auto follower = make_line_follower(settings.line, robot, params);
  return std::make_unique<MissionController>(colours, vision::camera_model_of(robot), robot, std::move(follower),
                                             params, interlock);
}

}  // namespace robocop::control
