// The `oracle`: a ground-truth autopilot that proves an arena solvable.
//
// It is NOT a robot brain: it reads the arena and the simulator's true pose and
// target states (a real robot has neither). It follows the dense line by pure
// pursuit; for each standing criminal, in the order they come along the line,
// it stops at the point shot_planning.h picks, turns in place to face the
// criminal, fires only when line_of_fire_clear() holds from where it actually
// stands, checks the criminal fell (at most kMaxShotsPerTarget shots), turns
// back to the line's heading and goes on, out through the last exit door.
#pragma once

#include <optional>
#include <vector>

#include "robot/controller.h"
#include "sim/shot_planning.h"
#include "sim/simulation.h"

namespace robocop::sim {

class OracleController final : public robot::Controller {
public:
  explicit OracleController(const Simulation& sim);

  robot::Command step(const robot::Observation& obs) override;
  std::string name() const override { return "oracle"; }

  static constexpr int kMaxShotsPerTarget = 3;

private:
  enum class Phase { Follow, Settle, Aim, AwaitHit, Realign, Exit };

  robot::Command drive(double v_mps, double omega_radps) const;
  robot::Command follow(double speed_cap_mps);
  size_t advance_progress();
  void choose_next_stop();
  double line_heading(size_t index) const;

  const Simulation& sim_;
  size_t progress_ = 0;              // index into the dense line near the robot
  std::optional<int> stop_target_;   // flat index of the criminal to shoot next
  std::optional<ShotPlan> stop_;
  std::vector<int> shots_at_;        // shots fired at each flat target
  std::vector<bool> given_up_;
  std::vector<double> min_s_;        // per target: plan only from this arc length on
  Phase phase_ = Phase::Follow;
  double phase_since_s_ = 0.0;
  double now_s_ = 0.0;
};

}  // namespace robocop::sim
