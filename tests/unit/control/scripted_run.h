// Scripted observations for the mission without the simulator (the tests of
// test_mission_states.cpp and test_mission_observer.cpp): synthetic camera
// frames (a dark floor; red criminals and green hostages drawn as upright
// boxes where the camera model puts a cylinder), line-sensor readings on or
// off the line, and time advancing at the camera rate. The scripted camera
// moves with the mission's own odometry of its commands (no slip), so a
// cylinder stays put in the world while the robot scans, turns and aims.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "control/mission_factory.h"
#include "control/odometry.h"
#include "robot/description.h"
#include "vision/colour_model.h"
#include "vision/perception.h"

namespace robocop::control {

inline void PrintTo(MissionController::State s, std::ostream* os) { *os << MissionController::state_name(s); }

namespace scripted {

using State = MissionController::State;

constexpr double kFrameRateHz = 30.0;
constexpr LineSensorReadings kOnLine{120, 130, 900, 125, 118};   // the middle sensor over the white line
constexpr LineSensorReadings kOffLine{120, 130, 126, 125, 118};  // all over the dark floor
const cv::Scalar kFloorBgr(8, 8, 8);
const cv::Scalar kCriminalBgr(20, 22, 160);
const cv::Scalar kHostageBgr(30, 140, 35);

struct Cylinder {
  Vec2 axis_m;          // in the odometry frame (the start pose)
  bool criminal = true;
  bool standing = true;
};

// The box an upright cylinder fills in the image when its axis is at
// `rel_m` from the camera (x forward, y left), or an empty rect when it is
// behind or too near: its rows from the camera model, a cylinder's width at
// its distance (no lean: an upright rectangle).
inline cv::Rect cylinder_box(const vision::CameraModel& cam, Vec2 rel_m) {
  const double near = rel_m.x - cam.target_diameter_m / 2;
  if (near < 0.2) return {};
  const double col = cam.cx() - cam.focal_px() * rel_m.y / rel_m.x;
  const double top = *cam.row_of(near, cam.target_height_m), bottom = *cam.row_of(near, 0.0);
  const double w = cam.width_rows_at(near);
  return {static_cast<int>(std::lround(col - w / 2)), static_cast<int>(std::lround(top)),
          static_cast<int>(std::lround(w)), static_cast<int>(std::lround(bottom - top))};
}

// A dark frame with the standing cylinders drawn as seen from `pose`; `tick`
// varies row 0 below the colours' darkest level (a live camera's noise: a
// frozen one repeats itself exactly).
inline cv::Mat render(const vision::CameraModel& cam, const robot::RobotDescription& robot, const robot::Pose& pose,
               const std::vector<Cylinder>& world, int tick) {
  cv::Mat frame(cam.height_px, cam.width_px, CV_8UC3, kFloorBgr);
  if (tick >= 0) frame.row(0).setTo(cv::Scalar::all(1 + tick % 5));
  const Vec2 camera = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * robot.camera.forward_m;
  for (const Cylinder& c : world) {
    if (!c.standing) continue;
    const cv::Rect box = cylinder_box(cam, rotate(c.axis_m - camera, -pose.theta_rad));
    if (box.area() > 0) cv::rectangle(frame, box, c.criminal ? kCriminalBgr : kHostageBgr, cv::FILLED);
  }
  return frame;
}

// Observations at the camera rate, one control tick per frame.
class ScriptedRun {
public:
  explicit ScriptedRun(MissionSettings settings = {}, MissionParams params = {})
      : camera_(vision::camera_model_of(robot_)),
        odometry_(robot_),
        mission_(make_mission_controller(robot_, settings, params)) {}

  Command tick() {
    const double t = ticks_ / kFrameRateHz;
    odometry_.advance(t, last_.left, last_.right);  // as the mission's own odometry does
    Observation obs;
    obs.time_s = t;
    obs.line_sensors = sensors;
    obs.last_command = last_;
    if (camera_on) {
      frame_ = render(camera_, robot_, odometry_.pose(), world, frozen ? -1 : ticks_);
      frame_time_s_ = t;
      obs.new_frame = true;
    }
    if (!frame_.empty()) {
      obs.frame = &frame_;
      obs.frame_time_s = frame_time_s_;
    }
    last_ = mission_->step(obs);
    if (last_.fire) fire_ticks.push_back(ticks_);
    ++ticks_;
    return last_;
  }
  // Ticks until `done` holds after a tick, at most `max_s` of mission time.
  bool run_until(const std::function<bool(const Command&)>& done, double max_s) {
    for (const int end = ticks_ + static_cast<int>(max_s * kFrameRateHz); ticks_ < end;)
      if (done(tick())) return true;
    return false;
  }
  bool run_until_state(State s, double max_s) {
    return run_until([&](const Command&) { return mission_->state() == s; }, max_s);
  }
  std::vector<State> states() const {
    std::vector<State> out;
    for (const auto& [t, s] : mission_->transitions()) out.push_back(s);
    return out;
  }
  double entered_s(State s, int nth = 0) const {
    for (const auto& [t, st] : mission_->transitions())
      if (st == s && nth-- == 0) return t;
    return -1.0;
  }
  double now_s() const { return (ticks_ - 1) / kFrameRateHz; }

  const MissionController& mission() const { return *mission_; }
  void observe(MissionObserver* observer) { mission_->set_observer(observer); }
  const vision::CameraModel& camera() const { return camera_; }
  const robot::Pose& pose() const { return odometry_.pose(); }

  LineSensorReadings sensors = kOnLine;
  std::vector<Cylinder> world;
  bool camera_on = true;
  bool frozen = false;
  std::vector<int> fire_ticks;

private:
  robot::RobotDescription robot_;
  vision::CameraModel camera_;
  Odometry odometry_;
  std::unique_ptr<MissionController> mission_;
  cv::Mat frame_;
  double frame_time_s_ = 0.0;
  Command last_;
  int ticks_ = 0;
};

inline bool halted(const Command& c) { return c.halt; }

// A criminal 1 m away, 40° left of the start heading.
const Vec2 kCriminalAt = unit(40.0 * std::numbers::pi / 180.0) * 1.0;

// The station at the start, up to the end of its scan.
inline void scan_first_station(ScriptedRun& run) {
  ASSERT_TRUE(run.run_until_state(State::Choose, 6.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose}));
}

inline int confirmed_criminals(const MissionController& m) {
  return static_cast<int>(std::count_if(m.tracker().tracks().begin(), m.tracker().tracks().end(),
                                        [&](const Track& t) { return m.tracker().confirmed_criminal(t); }));
}

}  // namespace scripted
}  // namespace robocop::control
