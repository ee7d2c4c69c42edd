#include "apps/eval_runner.h"

#include "apps/controller_factory.h"
#include "sim/actuation.h"
#include "sim/arena_generator.h"

namespace robocop::cli {

sim::RunResult run_eval_arena(const eval::RunSpec& spec) {
  sim::GeneratorOptions go;
  go.rooms = spec.rooms;
  go.ambient = spec.ambient;
  go.distractors = spec.distractors;
  const ControllerInfo& info = controller_info(spec.controller.name);
  sim::SimOptions options;
  options.seed = spec.noise_seed;
  options.render = info.needs_camera;
  sim::Simulation simulation(sim::generate_arena(spec.arena_seed, go), options);
  auto controller = make_controller(spec.controller.name, simulation, spec.controller.mission);
  sim::DirectActuation actuation;
  return simulation.run(*controller, actuation);
}

void check_eval_controller(const eval::ControllerChoice& choice) {
  const ControllerInfo& info = controller_info(choice.name);
  sim::GeneratorOptions go;
  go.rooms = 1;
  sim::SimOptions options;
  options.render = info.needs_camera;
  sim::Simulation simulation(sim::generate_arena(1, go), options);
  (void)make_controller(choice.name, simulation, choice.mission);
}

}  // namespace robocop::cli
