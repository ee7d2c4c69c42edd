// The path from a controller's Command to the simulated motors and gun.
//
// The simulator asks its Actuation, every physics tick, what drives the wheels
// and the trigger. DirectActuation passes the command straight through (an
// ideal motor driver). The firmware-in-the-loop path (src/fil/) instead sends
// the command over the wire protocol to the real AVR firmware under simavr and
// measures its PWM, direction and trigger pins; it also reports the line
// sensors as the firmware read them from its ADC.
#pragma once

#include <algorithm>
#include <string>

#include "common/line_sensors.h"
#include "robot/controller.h"

namespace robocop::sim {

struct ActuatorOutputs {
  double left = 0.0;   // signed duty driving each motor, -1..1
  double right = 0.0;
  bool fire = false;   // the trigger fired since the previous advance()
};

class Actuation {
public:
  virtual ~Actuation() = default;
  // The controller's decision, issued at simulated time t_s.
  virtual void command(const robot::Command& cmd, double t_s) = 0;
  // Runs the electronics up to t_s with the LDRs producing `analog` now.
  virtual ActuatorOutputs advance(double t_s, const LineSensorReadings& analog) = 0;
  // Line-sensor readings as the controller receives them.
  virtual LineSensorReadings reported_sensors() const = 0;
  virtual std::string name() const = 0;
};

class DirectActuation final : public Actuation {
public:
  void command(const robot::Command& cmd, double) override {
    out_.left = std::clamp(cmd.left, -1.0, 1.0);
    out_.right = std::clamp(cmd.right, -1.0, 1.0);
    if (cmd.fire) pending_fire_ = true;
  }
  ActuatorOutputs advance(double, const LineSensorReadings& analog) override {
    sensors_ = analog;
    ActuatorOutputs o = out_;
    o.fire = pending_fire_;
    pending_fire_ = false;
    return o;
  }
  LineSensorReadings reported_sensors() const override { return sensors_; }
  std::string name() const override { return "direct"; }

private:
  ActuatorOutputs out_;
  bool pending_fire_ = false;
  LineSensorReadings sensors_{};
};

}  // namespace robocop::sim
