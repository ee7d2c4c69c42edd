// The mission's senses: the camera frames' health (stopped, frozen), one
// perception pass per new frame feeding the tracker and the line follower,
// and the close door sightings that can hold stations off.
#include <algorithm>
#include <cstdint>

#include "control/mission.h"

namespace robocop::control {

namespace {
// FNV-1a over a sparse sample of the frame's bytes: enough to tell a frozen
// camera (identical frames) from a live one, at a fraction of a full hash.
constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;
constexpr int kHashRowStep = 7;    // every 7th row…
constexpr int kHashByteStep = 13;  // …every 13th byte, staggered by row

std::uint64_t frame_hash(const cv::Mat& m) {
  std::uint64_t h = kFnvOffset;
  for (int y = 0; y < m.rows; y += kHashRowStep) {
    const std::uint8_t* row = m.ptr<std::uint8_t>(y);
    const int n = m.cols * m.channels();
    for (int i = y % kHashByteStep; i < n; i += kHashByteStep) h = (h ^ row[i]) * kFnvPrime;
  }
  return h;
}
}  // namespace

bool MissionController::check_frames(const Observation& obs, std::string& fault) {
  if (!obs.frame) {
    if (obs.time_s > p_.frame_timeout_s) {
      fault = "no camera frames";
      return false;
    }
    return true;
  }
  if (obs.time_s - obs.frame_time_s > p_.frame_timeout_s) {
    fault = "camera frames stopped arriving";
    return false;
  }
  if (obs.new_frame) {
    const std::uint64_t h = frame_hash(*obs.frame);
    same_hash_ = (have_frame_ && h == last_hash_) ? same_hash_ + 1 : 0;
    last_hash_ = h;
    have_frame_ = true;
    if (same_hash_ >= p_.frozen_frames) {
      fault = "camera frames frozen";
      return false;
    }
  }
  return true;
}

void MissionController::perceive(const Observation& obs) {
  new_perception_ = false;
  if (!obs.new_frame || !obs.frame) return;
  const auto targets = perception_.process(*obs.frame);
  perception_.mask(vision::ColourClass::Line, line_mask_);
  new_perception_ = true;
  frame_time_s_ = obs.frame_time_s;
  tracker_.observe(odometry_.pose(), targets, obs.time_s);
  notify_frame(targets);
  obstacles_.clear();
  for (const Track& t : tracker_.tracks())
    if (t.hostage_votes > 0 && t.views >= p_.obstacle_min_views) obstacles_.push_back(t.position_m);
  follower_->observe(line_input(obs));
  note_close_doors();
}

void MissionController::note_close_doors() {
  const int min_area = std::max(p_.door_min_area_px, camera_.width_px * camera_.height_px / p_.door_area_divisor);
  for (const vision::Blob& b : perception_.blobs_of(vision::ColourClass::Door)) {
    if (b.area < min_area) continue;
    const auto d = camera_.distance_from_floor(b.y + b.h);
    if (d && *d < p_.door_near_m) last_door_near_m_ = odometry_.distance_m();
  }
}

LineInput MissionController::line_input(const Observation& obs) const {
  LineInput in;
  in.time_s = obs.time_s;
  in.line_mask = new_perception_ ? &line_mask_ : nullptr;
  in.sensors = obs.line_sensors;
  if (new_perception_) in.blobs = perception_.blobs();
  in.pose = &odometry_.pose();
  in.obstacles = obstacles_;
  return in;
}

}  // namespace robocop::control
