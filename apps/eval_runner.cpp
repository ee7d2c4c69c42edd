#include "apps/eval_runner.h"

#include <cstdio>

#include "apps/controller_factory.h"
#include "sim/actuation.h"
#include "sim/arena_generator.h"

namespace robocop::cli {

namespace {

sim::Arena eval_arena(const eval::RunSpec& spec) {
  sim::GeneratorOptions go;
  go.rooms = spec.rooms;
  go.ambient = spec.ambient;
  go.distractors = spec.distractors;
  go.variety = spec.variety;
  return sim::generate_arena(spec.arena_seed, go);
}

sim::SimOptions eval_options(const eval::RunSpec& spec, bool render) {
  sim::SimOptions options;
  options.seed = spec.noise_seed;
  options.render = render || controller_info(spec.controller.name).needs_camera;
  return options;
}

}  // namespace

sim::RunResult run_eval_arena(const eval::RunSpec& spec) {
  sim::Simulation simulation(eval_arena(spec), eval_options(spec, false));
  auto controller = make_controller(spec.controller.name, simulation, spec.controller.mission);
  sim::DirectActuation actuation;
  return simulation.run(*controller, actuation);
}

sim::RunResult record_eval_run(const eval::RunSpec& spec, const SessionOptions& session) {
  sim::Simulation simulation(eval_arena(spec), eval_options(spec, true));
  auto controller = make_controller(spec.controller.name, simulation, spec.controller.mission);
  sim::DirectActuation actuation;
  SimSession watch(simulation, *controller, session);
  const sim::RunResult result = watch.run(actuation);
  char arena[160];
  std::snprintf(arena, sizeof arena, "sweep run %d (arena seed %llu, darkness %.3f)", spec.index,
                static_cast<unsigned long long>(spec.arena_seed), spec.darkness);
  watch.finish(result, {"robocop eval", arena, controller_description(spec.controller.name, spec.controller.mission),
                       actuation.name()});
  return result;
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
