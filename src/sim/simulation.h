// One simulated run: the world, the robot's body, the clock and the referee.
//
// The loop advances in fixed physics ticks (default 120 Hz). Each tick:
//  1. the camera renders at the robot's camera.rate_hz (every 4th tick for the
//     default 30 Hz; at most once a tick; both eyes if the camera is stereo);
//  2. the line sensors are read and the Actuation runs the motor electronics
//     up to now (direct, or the real firmware under simavr);
//  3. the controller gets an Observation (frames, line sensors as reported,
//     time, its own last command — never the arena) and answers a Command,
//     handed to the Actuation;
//  4. a trigger edge fires the gun if the magazine has rounds and the cooldown
//     has passed; the projectile knocks down the first standing target it meets;
//  5. the body moves (diff_drive.h); touching a wall cancels the move and
//     counts one collision per contact episode; touching a standing cylinder
//     faster than tackle_speed_mps knocks it over, slower it blocks the move;
//     (a contact episode ends when the robot is 1 cm clear of every wall);
//  6. crossing the current room's exit door advances the room count; leaving
//     the last room's exit finishes the run; the time limit ends it too.
// Randomness (camera noise, sensor noise, slip, aim error) comes from separate
// streams derived from the run seed, so runs are reproducible bit for bit.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/rng.h"
#include "robot/controller.h"
#include "sim/actuation.h"
#include "sim/camera_renderer.h"
#include "sim/diff_drive.h"
#include "sim/run_record.h"
#include "sim/scoring.h"
#include "sim/world.h"

namespace robocop::sim {

struct SimOptions {
  double physics_hz = 120.0;
  bool render = true;          // false: controllers that need no camera run faster
  std::uint64_t seed = 1;      // noise streams
  // Camera faults, for testing how a controller copes (negative: never).
  double camera_stops_at_s = -1.0;    // no frame after this time
  double camera_freezes_at_s = -1.0;  // frames keep arriving but show the same picture
};

// What happened in one tick, for logs and pictures.
struct TickInfo {
  std::int64_t tick = 0;
  double time_s = 0.0;
  Pose pose;
  WheelState wheels;
  robot::Command command;
  ActuatorOutputs actuators;
  LineSensorReadings line_sensors{};
  bool new_frame = false;
  int shot = -1;               // index into RunRecord::shots if a shot left the gun
  bool collision = false;      // a wall collision began
  int tackled = -1;            // flat target index knocked over by the body
  int room_completed = -1;     // room index whose exit door was crossed
};

struct RunResult {
  Outcome outcome;
  ScoreBreakdown score;
  int shots_fired = 0;
  int rooms_completed = 0;
  int rooms_total = 0;
  std::string end_reason;      // "finished", "time limit", or "controller halted: ..."
  double wall_time_s = 0.0;
  std::int64_t ticks = 0;
  std::int64_t frames = 0;
  RunRecord record;
};

class Simulation {
public:
  Simulation(Arena arena, SimOptions options = {});
  Simulation(const Simulation&) = delete;             // renderers point into world_
  Simulation& operator=(const Simulation&) = delete;

  const World& world() const { return world_; }
  const SimOptions& options() const { return options_; }

  // Ground truth, for the oracle and for tests (never given to a Controller).
  const Pose& pose() const { return pose_; }
  const WheelState& wheels() const { return wheels_; }
  const std::vector<TargetInstance>& targets() const { return targets_; }
  const std::vector<TargetState>& target_states() const { return record_.target_states; }
  // What the run left so far (trajectory, shots, outcomes, collisions).
  const RunRecord& record() const { return record_; }
  int rooms_completed() const { return rooms_completed_; }
  int rounds_left() const { return rounds_left_; }
  double time_s() const { return static_cast<double>(tick_) / options_.physics_hz; }
  const cv::Mat& last_frame() const { return frame_; }

  // For tests: place the robot.
  void set_pose(const Pose& pose) { pose_ = pose; }

  using TickCallback = std::function<void(const TickInfo&, const Simulation&)>;

  // Runs to the end. `on_tick` (optional) sees every tick after it happened.
  RunResult run(robot::Controller& controller, Actuation& actuation,
                const TickCallback& on_tick = {});

  // One tick; returns false once the run has ended. run() is a loop over it.
  bool tick(robot::Controller& controller, Actuation& actuation, TickInfo& info);

  RunResult result() const;

  // Fires the gun now from the current pose (cooldown and magazine apply);
  // returns the shot index or -1. Exposed for tests.
  int fire_now();

private:
  void move_body(const ActuatorOutputs& out, TickInfo& info);
  bool frame_due() const;
  void check_doors(const Pose& before, TickInfo& info);

  World world_;
  SimOptions options_;
  double dt_s_;
  Rng camera_rng_, sensor_rng_, slip_rng_, aim_rng_;
  std::unique_ptr<CameraRenderer> left_eye_, right_eye_;
  cv::Mat frame_, frame_right_;
  Pose pose_;
  WheelState wheels_;
  std::vector<TargetInstance> targets_;
  RunRecord record_;
  robot::Command last_command_;
  std::int64_t tick_ = 0, frames_ = 0;
  double frame_time_s_ = 0.0;
  double last_shot_s_ = -1e9;
  int rounds_left_ = 0;
  int shots_fired_ = 0;
  int collisions_ = 0;
  bool in_contact_ = false;
  int rooms_completed_ = 0;
  bool ended_ = false;
  bool finished_ = false;
  std::string end_reason_;
};

}  // namespace robocop::sim
