// The robot's brain as a function of what a real robot can know.
//
// A Controller sees, each control tick, only an Observation: the newest camera
// frame(s) (when one arrived), the five line-sensor readings, the time, and its
// own previous command. It never sees the arena. It answers with a Command:
// wheel duties in [-1, 1] (sign = direction), whether to pull the trigger, and
// optionally that it gives up (with the reason, reported by the run).
// The same Controller drives the simulator and a real robot.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "common/line_sensors.h"

namespace robocop::robot {

struct Command {
  double left = 0.0;   // wheel duty, -1 (full reverse) .. 1 (full forward)
  double right = 0.0;
  bool fire = false;   // pull the trigger this tick
  bool halt = false;   // the controller stops the run (fault or done)
  std::string halt_reason;
};

struct Observation {
  double time_s = 0.0;
  bool new_frame = false;       // a frame arrived since the previous tick
  const cv::Mat* frame = nullptr;        // newest BGR frame (left eye if stereo)
  const cv::Mat* frame_right = nullptr;  // right eye when the camera is stereo
  double frame_time_s = 0.0;    // when `frame` was captured
  LineSensorReadings line_sensors{};
  Command last_command;         // what this controller asked for last tick
};

class Controller {
public:
  virtual ~Controller() = default;
  virtual Command step(const Observation& obs) = 0;
  virtual std::string name() const = 0;
};

}  // namespace robocop::robot
