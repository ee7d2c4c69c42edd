// One run of an evaluation sweep, bound to the controller factory: generates
// the run's arena (its seed, rooms, distractors, ambient = 1 - darkness),
// simulates it with the named controller and settings (rendering the camera
// only if that controller needs it) and returns the simulator's result.
// This is the RunFn that `robocop eval` hands to eval::run_sweep; it keeps
// src/eval free of apps/. Safe to call from several threads at once: each
// call owns its arena, simulation and controller.
// record_eval_run() runs the same run again, recorded (sim_session.h): the
// camera renders for the recording, which changes no other random stream,
// so the result is the sweep's.
#pragma once

#include <string>

#include "apps/sim_session.h"
#include "eval/sweep.h"
#include "sim/simulation.h"

namespace robocop::cli {

sim::RunResult run_eval_arena(const eval::RunSpec& spec);

// The run, recorded into `session.record_dir` (report.html and the rest); returns its result.
sim::RunResult record_eval_run(const eval::RunSpec& spec, const SessionOptions& session);

// Throws InputError if the factory cannot make the sweep's controller with
// its settings (tried once on a small arena before any worker starts).
void check_eval_controller(const eval::ControllerChoice& choice);

}  // namespace robocop::cli
