#include "control/pid.h"

#include <algorithm>
#include <cmath>

namespace robocop::control {

double Pid::update(double e, double dt_s) {
  if (!std::isfinite(e) || !(dt_s > 0.0) || !std::isfinite(dt_s)) return output_;
  if (!primed_) {
    prev_error_ = e;
    derivative_ = 0.0;
    primed_ = true;
  }
  integral_ = std::clamp(integral_ + e * dt_s, -g_.integral_limit, g_.integral_limit);
  const double raw_d = (e - prev_error_) / dt_s;
  if (g_.derivative_tau_s > 0.0) {
    const double a = dt_s / (g_.derivative_tau_s + dt_s);
    derivative_ += a * (raw_d - derivative_);
  } else {
    derivative_ = raw_d;
  }
  prev_error_ = e;
  const double u = g_.kp * e + g_.ki * integral_ + g_.kd * derivative_;
  output_ = std::clamp(u, -g_.output_limit, g_.output_limit);
  return output_;
}

void Pid::reset() {
  integral_ = 0.0;
  prev_error_ = 0.0;
  derivative_ = 0.0;
  output_ = 0.0;
  primed_ = false;
}

}  // namespace robocop::control
