#include "apps/controller_factory.h"

#include "common/errors.h"
#include "control/line_fit.h"
#include "control/line_sensors_follow.h"
#include "control/line_tutorial.h"
#include "control/mission.h"
#include "sim/oracle_controller.h"
#include "vision/colour_model.h"

namespace robocop::cli {

const std::vector<ControllerInfo>& controller_catalogue() {
  static const std::vector<ControllerInfo> catalogue = {
      {"mission",
       "the robot's brain: sees only camera frames, line sensors and its own odometry; follows the "
       "line (--line), scans for targets, shoots criminals through the fire interlock (or tackles them)",
       true},
      {"oracle",
       "ground-truth autopilot: reads the arena and the true pose (no real robot can), to prove an "
       "arena solvable; not a robot brain",
       false},
  };
  return catalogue;
}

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

std::unique_ptr<control::LineFollower> make_line_follower(const std::string& line, const sim::Arena& arena) {
  if (line == "camera") {
    control::FitLineParams p;
    p.camera = camera_model_of(arena);
    p.camera_forward_m = arena.camera.forward_m;
    return std::make_unique<control::FitLineFollower>(p);
  }
  if (line == "tutorial") return std::make_unique<control::TutorialLineFollower>();
  if (line == "sensors") {
    control::SensorLineParams p;
    return std::make_unique<control::SensorLineFollower>(p);
  }
  throw InputError("--line: unknown line follower '" + line + "', expected camera, tutorial or sensors");
}

std::unique_ptr<control::Controller> make_mission(const sim::Arena& arena, const ControllerSettings& settings) {
  const auto model = vision::parse_model(settings.model);
  if (!model) throw InputError("--model: unknown colour model '" + settings.model + "', expected chroma or tutorial");
  control::MissionParams params;
  params.tackle = settings.tackle;
  return std::make_unique<control::MissionController>(vision::default_colours(*model), camera_model_of(arena),
                                                      arena.robot, make_line_follower(settings.line, arena),
                                                      params);
}

const ControllerInfo& controller_info(const std::string& name) {
  for (const auto& c : controller_catalogue())
    if (c.name == name) return c;
  std::string known;
  for (const auto& c : controller_catalogue()) known += (known.empty() ? "" : ", ") + c.name;
  throw InputError("--controller: unknown controller '" + name + "', expected one of: " + known);
}

std::unique_ptr<control::Controller> make_controller(const std::string& name, const sim::Simulation& sim,
                                                     const ControllerSettings& settings) {
  controller_info(name);  // validates
  if (name == "oracle") return std::make_unique<sim::OracleController>(sim);
  if (name == "mission") return make_mission(sim.world().arena(), settings);
  throw InputError("--controller: '" + name + "' is not available in this build");
}

}  // namespace robocop::cli
