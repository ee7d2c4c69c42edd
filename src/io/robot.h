// The robot's body as the host sees it: wheels, gun, line sensors.
//
// Implemented by the protocol-speaking robot (a real AVR over a serial port, or
// the real firmware under simavr), so a mission runner cannot tell them apart.
// Wheel duties are in [-1, 1]; sign is direction. Methods throw
// std::runtime_error when the link fails beyond its retries.
#pragma once

#include "common/line_sensors.h"

namespace robocop::io {

class Robot {
public:
  virtual ~Robot() = default;
  virtual void set_wheels(double left, double right) = 0;
  virtual void stop() = 0;
  virtual void fire() = 0;
  virtual LineSensorReadings read_line_sensors() = 0;
};

}  // namespace robocop::io
