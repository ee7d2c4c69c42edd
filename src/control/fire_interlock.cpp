#include "control/fire_interlock.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace robocop::control {

const char* to_string(InterlockReason r) {
  switch (r) {
    case InterlockReason::NoRequest: return "no request";
    case InterlockReason::Clear: return "clear";
    case InterlockReason::NoTarget: return "no target";
    case InterlockReason::FrameTooOld: return "frame too old";
    case InterlockReason::NotCriminal: return "target is not a criminal";
    case InterlockReason::NotConfident: return "classification not confident";
    case InterlockReason::NotConfirmed: return "classification not confirmed";
    case InterlockReason::TooCloseOrUnknown: return "target too close or distance unknown";
    case InterlockReason::OutOfRange: return "target out of sure range";
    case InterlockReason::CutByBorder: return "target cut by the image border";
    case InterlockReason::GunOffTarget: return "gun not on the target";
    case InterlockReason::HostageInLineOfFire: return "hostage near the line of fire";
    case InterlockReason::DistanceUnknown: return "distance unknown";
    case InterlockReason::HostageInTacklePath: return "hostage in the tackle path";
  }
  return "?";
}

namespace {
using R = InterlockReason;

// A whole cylinder's width [px] at a target's distance_m, which is to its
// axis (targets.h); width_rows_at() takes the near surface's.
double whole_width_px(const vision::CameraModel& cam, const vision::Target& t) {
  return cam.width_rows_at(t.distance_m - cam.target_diameter_m / 2.0);
}
InterlockVerdict no(InterlockReason why) { return {false, why}; }
constexpr InterlockVerdict kClear{true, R::Clear};

InterlockVerdict common_checks(const InterlockParams& p, const InterlockInput& in) {
  if (!in.aim || !in.camera) return no(R::NoTarget);
  if (!(in.frame_age_s <= p.max_frame_age_s)) return no(R::FrameTooOld);
  if (in.aim->kind != vision::ColourClass::Criminal) return no(R::NotCriminal);
  if (in.aim->confidence < p.min_confidence) return no(R::NotConfident);
  if (in.confirmations < p.min_confirmations) return no(R::NotConfirmed);
  return kClear;
}

// The nearest distance a hostage blob's silhouette allows, or nullopt if the
// blob is not a whole cylinder with both edges in the image.
std::optional<double> hostage_nearest_m(const InterlockParams& p, const vision::CameraModel& cam,
                                        const vision::Blob& b) {
  if (b.y <= 0 || b.y + b.h >= cam.height_px) return std::nullopt;
  const auto from_top = cam.distance_from_top(b.y);
  const auto from_floor = cam.distance_from_floor(b.y + b.h);
  if (!from_top || !from_floor) return std::nullopt;
  if (std::fabs(std::log(*from_top / *from_floor)) > std::log1p(p.silhouette_agreement)) return std::nullopt;
  const auto top_near = cam.distance_from_top(b.y - p.edge_slack_px);
  const auto floor_near = cam.distance_from_floor(b.y + b.h + p.edge_slack_px);
  if (!top_near || !floor_near) return std::nullopt;
  return std::min(*top_near, *floor_near);
}

// The farthest distance the criminal's silhouette allows (its top may be cut:
// then the floor contact alone), or nullopt without a floor contact.
std::optional<double> criminal_farthest_m(const InterlockParams& p, const vision::CameraModel& cam,
                                          const vision::Target& t) {
  if (t.y + t.h >= cam.height_px) return std::nullopt;
  const auto floor_far = cam.distance_from_floor(t.y + t.h - p.edge_slack_px);
  if (!floor_far) return std::nullopt;
  double farthest = *floor_far;
  if (t.y > 0) {
    const auto top_far = cam.distance_from_top(t.y + p.edge_slack_px);
    if (!top_far) return std::nullopt;
    farthest = std::max(farthest, *top_far);
  }
  return farthest;
}

bool hostage_in_band(const InterlockParams& p, const InterlockInput& in, double left_col, double right_col,
                     const vision::Target* behind_of) {
  std::optional<double> criminal_far;
  // Only a whole criminal stops the whole dispersion cone: behind a partly
  // hidden one, nothing is exempt.
  if (behind_of && p.allow_hostage_behind &&
      behind_of->w >= p.min_visible_width * whole_width_px(*in.camera, *behind_of))
    criminal_far = criminal_farthest_m(p, *in.camera, *behind_of);
  for (const vision::Blob& b : in.hostage_blobs) {
    if (b.area < p.hostage_min_area) continue;
    if (!(b.x + b.w > left_col && b.x < right_col)) continue;
    if (criminal_far) {
      const auto hostage_near = hostage_nearest_m(p, *in.camera, b);
      if (hostage_near && *hostage_near >= *criminal_far + p.behind_margin_m) continue;  // wholly behind
    }
    return true;
  }
  return false;
}
}  // namespace

InterlockVerdict check_shot(const InterlockParams& p, const InterlockInput& in) {
  const InterlockVerdict base = common_checks(p, in);
  if (!base.allowed) return base;
  const vision::Target& t = *in.aim;
  if (!(t.distance_m >= p.min_range_m)) return no(R::TooCloseOrUnknown);
  if (t.distance_m > p.max_range_m) return no(R::OutOfRange);
  if (t.x <= 0 || t.x + t.w >= in.camera->width_px) return no(R::CutByBorder);
  const double gun_col = in.camera->cx();
  const double centre = t.x + t.w / 2.0;
  if (std::fabs(gun_col - centre) > p.centre_tolerance * t.w) return no(R::GunOffTarget);
  // The band is sized on a whole cylinder at least: a criminal partly hidden
  // by a hostage in front shows a sliver, and a band on the sliver's width
  // would miss the hostage beside it.
  const double whole_w = whole_width_px(*in.camera, t);
  const double band = p.band_factor * std::max<double>(t.w, whole_w);
  if (hostage_in_band(p, in, gun_col - band, gun_col + band, &t)) return no(R::HostageInLineOfFire);
  return kClear;
}

InterlockVerdict check_tackle(const InterlockParams& p, const InterlockInput& in) {
  const InterlockVerdict base = common_checks(p, in);
  if (!base.allowed) return base;
  const vision::Target& t = *in.aim;
  if (!(t.distance_m > 0)) return no(R::DistanceUnknown);
  // The body's swept band at the target's distance, in pixels, plus the box.
  const double body_px = p.robot_width_m / std::max(t.distance_m, p.tackle_min_distance_m) * in.camera->focal_px();
  const double centre = t.x + t.w / 2.0;
  const double half = std::max(body_px, static_cast<double>(t.w)) * 0.5 + t.w;
  // A tackle drives through whatever stands behind: no exception for it.
  if (hostage_in_band(p, in, centre - half, centre + half, nullptr)) return no(R::HostageInTacklePath);
  return kClear;
}

}  // namespace robocop::control
