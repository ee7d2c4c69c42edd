// Line following as the mission uses it: something that, given the newest
// line evidence, says how to drive to stay on the line.
//
// Evidence (LineInput): a binary line mask from the camera (CV_8UC1, 255 =
// line; only on ticks when a new frame arrived, else nullptr) and the five
// LED-LDR readings (every tick). A follower answers a Steer: forward speed as
// a fraction of the cruise speed (negative = reverse), turn rate as a fraction
// of the maximum (+ = left, counter-clockwise), whether it sees the line, and
// its lateral error for logs. Followers keep their own state (PID integrals,
// last decision) between calls; reset() clears it (after the mission turned
// the robot away from the line and back).
//
// Implementations: TutorialLineFollower (the tutorial's 4-group algorithm),
// FitLineFollower (a line fitted on the floor plane, PID on offset and
// heading), SensorLineFollower (weighted average of calibrated LDRs, PID),
// DoorFollower (no line: steers for the exit door by its colour).
#pragma once

#include <span>
#include <string>

#include <opencv2/core.hpp>

#include "common/line_sensors.h"
#include "common/vec2.h"
#include "robot/pose.h"
#include "vision/blobs.h"
#include "vision/targets.h"

namespace robocop::control {

struct LineInput {
  double time_s = 0.0;
  const cv::Mat* line_mask = nullptr;  // new camera evidence this tick, or nullptr
  LineSensorReadings sensors{};
  // The same frame's blobs of every colour class (empty without a new frame);
  // only the door follower uses them.
  std::span<const vision::Blob> blobs{};
  // The robot's own odometry pose (nullptr: unknown) and, in that frame, the
  // tracked targets that were ever seen as a hostage (a hostage must never be
  // touched; criminals are not listed); only the door follower uses them.
  const robot::Pose* pose = nullptr;
  std::span<const Vec2> obstacles{};
};

struct Steer {
  double forward = 0.0;  // -1..1, fraction of the cruise speed
  double turn = 0.0;     // -1..1, fraction of the maximum turn rate, + = left
  bool line_seen = false;
  double error = 0.0;    // follower-specific lateral error (for logs and tests), in error_unit()
};

class LineFollower {
public:
  virtual ~LineFollower() = default;
  virtual Steer update(const LineInput& in) = 0;
  virtual void reset() = 0;
  virtual std::string name() const = 0;
  // The unit of Steer::error, for logs and plots.
  virtual const char* error_unit() const { return "m"; }
  // Every new frame, in every mission state (while it scans, aims, ...), not
  // only while following: a follower that maps what it sees listens here.
  virtual void observe(const LineInput&) {}
  // Whether the mission may stop here for a station (turn in place).
  virtual bool station_allowed() const { return true; }
  // Whether the line ends at each exit door, so that a lost line means
  // "carry straight on through the door" before searching.
  virtual bool line_ends_at_doors() const { return true; }
};

}  // namespace robocop::control
