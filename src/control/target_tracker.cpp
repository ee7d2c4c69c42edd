#include "control/target_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace robocop::control {

Vec2 TargetTracker::world_point(const robot::Pose& pose, double bearing_rad, double distance_m) const {
  const Vec2 cam = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * params_.camera_forward_m;
  return cam + unit(pose.theta_rad + bearing_rad) * distance_m;
}

void TargetTracker::observe(const robot::Pose& pose, std::span<const vision::Target> targets, double time_s) {
  for (const vision::Target& t : targets) {
    if (t.distance_m <= 0.0 || t.distance_m > params_.max_distance_m) continue;
    const Vec2 p = world_point(pose, t.bearing_rad, t.distance_m);
    // Same-kind tracks first: a criminal standing 0.12 m from a hostage is
    // closer than the distance error of a far detection, and must not share
    // the hostage's track. A detection of the other kind joins a track only
    // when it falls almost on it (two cylinders cannot stand that close): then
    // it is a misclassification, and counts as a vote against.
    const bool hostage = t.kind == vision::ColourClass::Hostage;
    Track* best = nullptr;
    double best_d = params_.associate_m;
    Track* other = nullptr;
    double other_d = params_.confuse_m;
    for (Track& tr : tracks_) {
      const double d = norm(tr.position_m - p);
      if (tr.is_hostage() == hostage) {
        if (d < best_d) {
          best_d = d;
          best = &tr;
        }
      } else if (d < other_d) {
        other_d = d;
        other = &tr;
      }
    }
    if (!best) best = other;
    if (!best) {
      tracks_.push_back({});
      best = &tracks_.back();
      best->position_m = p;
    } else {
      // A running mean at first, then an exponential one: a track follows the
      // slow drift of odometry instead of freezing where it was first seen.
      const double w = std::max(1.0 / (best->views + 1), params_.min_weight);
      best->position_m = best->position_m * (1.0 - w) + p * w;
    }
    ++best->views;
    if (t.kind == vision::ColourClass::Hostage) ++best->hostage_votes;
    else ++best->criminal_votes;
    best->last_seen_s = time_s;
  }
}

}  // namespace robocop::control
