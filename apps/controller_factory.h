// The controllers `robocop sim` (and later `robocop eval`) can run, by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "sim/simulation.h"

namespace robocop::cli {

// Choices of the vision-based mission (ignored by the oracle).
struct ControllerSettings {
  std::string line = "sensors";    // line follower: sensors (LDRs), camera (fitted line), tutorial
  std::string model = "chroma";    // colour model: chroma, tutorial (BGR +- 10 box)
  bool tackle = false;             // knock criminals over instead of shooting
  bool trace = false;              // mission: print its decisions to stderr
};

struct ControllerInfo {
  std::string name;
  std::string help;
  bool needs_camera = false;
};

const std::vector<ControllerInfo>& controller_catalogue();

// Throws InputError naming the unknown controller and listing the known ones.
std::unique_ptr<control::Controller> make_controller(const std::string& name, const sim::Simulation& sim,
                                                     const ControllerSettings& settings = {});

const ControllerInfo& controller_info(const std::string& name);

// `--controller` help text: `lead`, then one line per controller in the catalogue.
std::string controllers_help(const std::string& lead);

// The vision-based mission for this arena's robot (control/mission_factory.h);
// bad settings are InputErrors.
std::unique_ptr<control::Controller> make_mission(const sim::Arena& arena, const ControllerSettings& settings);

}  // namespace robocop::cli
