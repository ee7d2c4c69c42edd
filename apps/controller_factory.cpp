#include "apps/controller_factory.h"

#include "common/errors.h"
#include "control/mission_factory.h"
#include "sim/oracle_controller.h"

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

std::unique_ptr<control::Controller> make_mission(const sim::Arena& arena, const ControllerSettings& settings) {
  try {
    return control::make_mission_controller(arena, {settings.line, settings.model, settings.tackle, settings.trace});
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mission: ") + e.what());
  }
}

std::string controllers_help(const std::string& lead) {
  std::string s = lead + " Available:";
  for (const auto& c : controller_catalogue()) s += "\n  " + c.name + ": " + c.help;
  return s;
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
