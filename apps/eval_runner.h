// One run of an evaluation sweep, bound to the controller factory: generates
// the run's arena (its seed, rooms, distractors, ambient = 1 - darkness),
// simulates it with the named controller and settings (rendering the camera
// only if that controller needs it) and returns the simulator's result.
// This is the RunFn that `robocop eval` hands to eval::run_sweep; it keeps
// src/eval free of apps/. Safe to call from several threads at once: each
// call owns its arena, simulation and controller.
#pragma once

#include "eval/sweep.h"
#include "sim/simulation.h"

namespace robocop::cli {

sim::RunResult run_eval_arena(const eval::RunSpec& spec);

// Throws InputError if the factory cannot make the sweep's controller with
// its settings (tried once on a small arena before any worker starts).
void check_eval_controller(const eval::ControllerChoice& choice);

}  // namespace robocop::cli
