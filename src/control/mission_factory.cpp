#include "control/mission_factory.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "control/door_follow.h"
#include "control/line_fit.h"
#include "control/line_sensors_follow.h"
#include "control/line_tutorial.h"
#include "vision/colour_model.h"

namespace robocop::control {

vision::CameraModel camera_model_of(const sim::Arena& arena) {
  vision::CameraModel cam;
  cam.width_px = arena.camera.width_px;
  cam.height_px = arena.camera.height_px;
  cam.hfov_deg = arena.camera.hfov_deg;
  cam.height_m = arena.camera.height_m;
  cam.tilt_deg = arena.camera.tilt_deg;
  cam.target_height_m = arena.target_height_m;
  cam.target_diameter_m = arena.target_diameter_m;
  return cam;
}

std::unique_ptr<LineFollower> make_line_follower(const std::string& line, const sim::Arena& arena) {
  if (line == "camera") {
    FitLineParams p;
    p.camera = camera_model_of(arena);
    p.camera_forward_m = arena.camera.forward_m;
    return std::make_unique<FitLineFollower>(p);
  }
  if (line == "tutorial") return std::make_unique<TutorialLineFollower>();
  if (line == "door") {
    // The mission drives Steer::forward = 1 at cruise_duty and Steer::turn = 1
    // at ±turn_duty on the wheels (its default parameters).
    const MissionParams m;
    const sim::RobotParams& r = arena.robot;
    DoorFollowParams p;
    p.camera = camera_model_of(arena);
    p.cruise_mps = m.cruise_duty * r.max_wheel_speed_radps * r.wheel_radius_m;
    p.turn_rate_radps = 2.0 * m.turn_duty * r.max_wheel_speed_radps * r.wheel_radius_m / r.wheel_separation_m;
    p.robot_half_m = 0.5 * std::max(r.length_m, r.width_m);
    p.map.camera_forward_m = arena.camera.forward_m;
    p.wall_height_m = arena.wall_height_m;
    return std::make_unique<DoorFollower>(p);
  }
  if (line == "sensors") return std::make_unique<SensorLineFollower>(SensorLineParams{});
  throw std::invalid_argument("unknown line follower '" + line + "', expected camera, tutorial, sensors or door");
}

std::unique_ptr<MissionController> make_mission_controller(const sim::Arena& arena, const MissionSettings& settings,
                                                           MissionParams params, InterlockParams interlock) {
  const auto model = vision::parse_model(settings.model);
  if (!model) throw std::invalid_argument("unknown colour model '" + settings.model + "', expected chroma or tutorial");
  params.tackle = settings.tackle;
  if (settings.trace) params.trace = stderr;
  interlock.robot_width_m = arena.robot.width_m;
  return std::make_unique<MissionController>(vision::default_colours(*model), camera_model_of(arena), arena.robot,
                                             make_line_follower(settings.line, arena), params, interlock);
}

}  // namespace robocop::control
