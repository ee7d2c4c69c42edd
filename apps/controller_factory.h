// The controllers `robocop sim` and `robocop eval` can run: one registry of
// {name, help, whether it needs camera frames, factory}. The CLI validates
// `--controller` against it and prints its help from it; eval builds from it.
#pragma once

#include <memory>
#include <span>
#include <string>

#include <CLI/CLI.hpp>

#include "control/mission_factory.h"
#include "robot/controller.h"
#include "sim/simulation.h"

namespace robocop::cli {

struct ControllerInfo {
  const char* name;
  const char* help;
  bool needs_camera;
  std::unique_ptr<robot::Controller> (*make)(const sim::Simulation& sim, const control::MissionSettings& settings);
};

std::span<const ControllerInfo> controller_catalogue();

// Throws InputError naming the unknown controller and listing the known ones.
const ControllerInfo& controller_info(const std::string& name);

std::unique_ptr<robot::Controller> make_controller(const std::string& name, const sim::Simulation& sim,
                                                   const control::MissionSettings& settings = {});

// For reports: "mission (line sensors, colours chroma)", or the controller's name.
std::string controller_description(const std::string& name, const control::MissionSettings& settings);

// `--controller` help text: `lead`, then one line per controller in the catalogue.
std::string controllers_help(const std::string& lead);
// `--line` help text: one line per follower in control::line_followers().
std::string followers_help(const std::string& lead);

// --line, --model and --tackle of the mission, validated against the
// registries (control::line_followers(), vision::colour_models()).
struct MissionOptions {
  CLI::Option* line;
  CLI::Option* model;
  CLI::Option* tackle;
};
MissionOptions add_mission_options(CLI::App& cmd, control::MissionSettings& settings);

// The vision-based mission for the robot as this arena runs it
// (control/mission_factory.h); bad settings are InputErrors.
std::unique_ptr<robot::Controller> make_mission(const sim::Arena& arena, const control::MissionSettings& settings);

}  // namespace robocop::cli
