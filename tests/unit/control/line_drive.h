// Test harness: a Controller that only follows the line with one LineFollower,
// standing in for the mission. Camera followers get vision's Line-class mask of
// each new frame (vision::Perception, default colours); every follower gets the
// line sensors. Steer → wheel duties by steer_to_command (cruise 0.6, turn 0.4).
// End of the line: when the follower loses the line after it was last seen
// going straight (|turn| ≤ 0.35), the harness drives straight on for up to
// coast_s — the line ends at the last exit door, beyond the camera's near
// edge (0.27 m ahead of the axle) and the sensors (0.09 m); the mission does
// the same on its own terms.
// Also measures, per tick, the true pose's distance to the dense line (windowed
// search around the last nearest point).
#pragma once

#include <cmath>
#include <limits>
#include <memory>

#include <opencv2/core.hpp>

#include "robot/controller.h"
#include "control/line_following.h"
#include "control/line_steer.h"
#include "control/mission_factory.h"
#include "sim/simulation.h"
#include "vision/colour_model.h"
#include "vision/perception.h"

namespace robocop::linetest {

class LineDriveController final : public robot::Controller {
public:
  LineDriveController(control::LineFollower& follower, const sim::Arena& arena, bool use_camera,
                      double coast_s = 2.0)
      : follower_(follower), use_camera_(use_camera), coast_s_(coast_s) {
    if (use_camera) perception_ = std::make_unique<vision::Perception>(vision::default_colours(), vision::camera_model_of(sim::robot_as_run(arena)));
  }

  robot::Command step(const robot::Observation& obs) override {
    control::LineInput in;
    in.time_s = obs.time_s;
    in.sensors = obs.line_sensors;
    if (use_camera_ && obs.new_frame && obs.frame) {
      perception_->process(*obs.frame);
      perception_->mask(vision::ColourClass::Line, mask_);
      in.line_mask = &mask_;
    }
    control::Steer s = follower_.update(in);
    if (s.line_seen) {
      last_seen_turn_ = s.turn;
      seen_ = true;
      lost_since_ = -1.0;
    } else if (seen_) {
      if (lost_since_ < 0.0) lost_since_ = obs.time_s;
      if (std::abs(last_seen_turn_) <= 0.35 && obs.time_s - lost_since_ < coast_s_) {
        s.forward = 1.0;
        s.turn = 0.0;
        ++coast_ticks_;
      }
    }
    return control::steer_to_command(s, 0.6, 0.4);
  }
  std::string name() const override { return "line-" + follower_.name(); }
  long coast_ticks() const { return coast_ticks_; }

private:
  control::LineFollower& follower_;
  bool use_camera_;
  double coast_s_;
  std::unique_ptr<vision::Perception> perception_;
  cv::Mat mask_;
  double last_seen_turn_ = 0.0;
  double lost_since_ = -1.0;
  bool seen_ = false;
  long coast_ticks_ = 0;
};

// Mean |distance| from the true pose to the dense line, tracked along it.
class LineErrorMeter {
public:
  explicit LineErrorMeter(const sim::DenseLine& line) : line_(line) {}
  void add(const robot::Pose& pose) {
    const Vec2 p{pose.x_m, pose.y_m};
    const std::size_t n = line_.points.size();
    if (n == 0) return;
    const std::size_t lo = index_ > 200 ? index_ - 200 : 0;
    const std::size_t hi = std::min(n, index_ + 200);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = lo; i < hi; ++i) {
      const double d = norm(line_.points[i] - p);
      if (d < best) {
        best = d;
        index_ = i;
      }
    }
    last_ = best;
    sum_ += best;
    max_ = std::max(max_, best);
    ++count_;
  }
  double mean() const { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }
  double max() const { return max_; }
  double last() const { return last_; }

private:
  const sim::DenseLine& line_;
  std::size_t index_ = 0;
  double sum_ = 0.0, max_ = 0.0, last_ = 0.0;
  long count_ = 0;
};

}  // namespace robocop::linetest
