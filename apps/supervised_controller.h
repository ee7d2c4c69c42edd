// Between a run's loop and its brain: a controller that passes observations
// and commands through untouched, measures each step's wall time (the
// simulator's control-loop latency), and can end the run cleanly. Once
// stop() was asked (the live view's q) or the process got SIGINT/SIGTERM
// while an InterruptGuard is alive, every step answers: wheels stopped, halt,
// with the reason; the run then ends as any halted run does, and its
// recording is finished and whole.
#pragma once

#include <chrono>
#include <string>

#include "robot/controller.h"

namespace robocop::cli {

// While alive, SIGINT and SIGTERM only set a flag (interrupted()); a second
// signal gets the default action. Restores the previous handlers.
class InterruptGuard {
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  static bool interrupted();
  static int signal_number();  // the signal received, 0 if none
};

class SupervisedController final : public robot::Controller {
public:
  explicit SupervisedController(robot::Controller& inner) : inner_(inner) {}

  robot::Command step(const robot::Observation& obs) override {
    if (stop_reason_.empty() && InterruptGuard::interrupted())
      stop_reason_ = "interrupted (signal " + std::to_string(InterruptGuard::signal_number()) + ")";
    if (!stop_reason_.empty()) {
      robot::Command c;
      c.halt = true;
      c.halt_reason = stop_reason_;
      last_step_ms_ = 0.0;
      return c;
    }
    const auto start = std::chrono::steady_clock::now();
    robot::Command c = inner_.step(obs);
    last_step_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return c;
  }
  std::string name() const override { return inner_.name(); }

  // From the next step on, the robot stops and the run ends with `reason`.
  void stop(std::string reason) {
    if (stop_reason_.empty()) stop_reason_ = std::move(reason);
  }
  bool stopped() const { return !stop_reason_.empty(); }
  double last_step_ms() const { return last_step_ms_; }

private:
  robot::Controller& inner_;
  std::string stop_reason_;
  double last_step_ms_ = 0.0;
};

}  // namespace robocop::cli
