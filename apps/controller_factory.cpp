#include "apps/controller_factory.h"

#include "common/errors.h"
#include "sim/oracle_controller.h"
#include "vision/colour_model.h"

namespace robocop::cli {

namespace {

std::unique_ptr<robot::Controller> make_mission_for(const sim::Simulation& sim,
                                                    const control::MissionSettings& settings) {
  return make_mission(sim.world().arena(), settings);
}

std::unique_ptr<robot::Controller> make_oracle(const sim::Simulation& sim, const control::MissionSettings&) {
  return std::make_unique<sim::OracleController>(sim);
}

constexpr ControllerInfo kControllers[] = {
    {"mission",
     "the robot's brain: sees only camera frames, line sensors and its own odometry; follows the "
     "line (--line), scans for targets, shoots criminals through the fire interlock (or tackles them)",
     true, make_mission_for},
    {"oracle",
     "ground-truth autopilot: reads the arena and the true pose (no real robot can), to prove an "
     "arena solvable; not a robot brain",
     false, make_oracle},
};

}  // namespace

std::span<const ControllerInfo> controller_catalogue() { return kControllers; }

std::unique_ptr<robot::Controller> make_mission(const sim::Arena& arena, const control::MissionSettings& settings) {
  try {
    return control::make_mission_controller(sim::robot_as_run(arena), settings);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mission: ") + e.what());
  }
}

std::string controller_description(const std::string& name, const control::MissionSettings& m) {
  if (name != "mission") return name;
  return "mission (line " + m.line + ", colours " + m.model + (m.tackle ? ", tackle" : "") + ")";
}

std::string controllers_help(const std::string& lead) {
  std::string s = lead + " Available:";
  for (const auto& c : controller_catalogue()) s += std::string("\n  ") + c.name + ": " + c.help;
  return s;
}

std::string followers_help(const std::string& lead) {
  std::string s = lead;
  for (const auto& f : control::line_followers()) s += std::string("\n  ") + f.name + ": " + f.help;
  return s;
}

MissionOptions add_mission_options(CLI::App& cmd, control::MissionSettings& settings) {
  std::vector<std::string> lines, models;
  for (const auto& f : control::line_followers()) lines.emplace_back(f.name);
  std::string model_help = "Colour model of the mission:";
  for (const auto& m : vision::colour_models()) {
    models.emplace_back(m.name);
    model_help += std::string("\n  ") + m.name + ": " + m.help;
  }
  MissionOptions o;
  o.line = cmd.add_option("--line", settings.line, followers_help("Line follower of the mission:"))
               ->check(CLI::IsMember(lines))
               ->capture_default_str();
  o.model = cmd.add_option("--model", settings.model, model_help)->check(CLI::IsMember(models))->capture_default_str();
  o.tackle = cmd.add_flag("--tackle", settings.tackle, "Mission knocks criminals over instead of shooting");
  return o;
}

const ControllerInfo& controller_info(const std::string& name) {
  for (const auto& c : controller_catalogue())
    if (c.name == name) return c;
  std::string known;
  for (const auto& c : controller_catalogue()) known += (known.empty() ? "" : ", ") + std::string(c.name);
  throw InputError("--controller: unknown controller '" + name + "', expected one of: " + known);
}

std::unique_ptr<robot::Controller> make_controller(const std::string& name, const sim::Simulation& sim,
                                                   const control::MissionSettings& settings) {
  return controller_info(name).make(sim, settings);
}

}  // namespace robocop::cli
