// A discrete PID controller for the line followers.
//
// Model: u = kp·e + ki·∫e dt + kd·de/dt, with the time step given by the
// caller (time is an input, never read here). The integral is clamped to
// ±integral_limit (anti-windup; 0 disables the integral term's clamp only if
// ki = 0), the derivative is taken on the error and low-pass filtered with a
// first-order filter of time constant derivative_tau_s (0 = unfiltered), and
// the output is clamped to ±output_limit. The first update after reset() has
// no derivative kick (the previous error is taken to equal the current one).
// Non-finite errors or dt ≤ 0 leave the state unchanged and return the last
// output. Pure arithmetic: no allocation, no clock.
#pragma once

namespace robocop::control {

struct PidGains {
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
  double integral_limit = 1.0;    // |∫e dt| ≤ this [error·s]
  double output_limit = 1.0;      // |u| ≤ this
  double derivative_tau_s = 0.0;  // low-pass on de/dt [s]
};

class Pid {
public:
  explicit Pid(const PidGains& gains = {}) : g_(gains) {}

  // One step with error `e` after `dt_s` seconds; returns the clamped output.
  double update(double e, double dt_s);
  void reset();

  double integral() const { return integral_; }
  double derivative() const { return derivative_; }
  double output() const { return output_; }
  const PidGains& gains() const { return g_; }

private:
  PidGains g_;
  double integral_ = 0.0;
  double prev_error_ = 0.0;
  double derivative_ = 0.0;
  double output_ = 0.0;
  bool primed_ = false;
};

}  // namespace robocop::control
