#include "control/fire_interlock.h"

#include <algorithm>
#include <cmath>

namespace robocop::control {

namespace {
InterlockVerdict no(const char* why) { return {false, why}; }

InterlockVerdict common_checks(const InterlockParams& p, const InterlockInput& in) {
  if (!in.aim || !in.camera) return no("no target");
  if (!(in.frame_age_s <= p.max_frame_age_s)) return no("frame too old");
  if (in.aim->kind != vision::ColourClass::Criminal) return no("target is not a criminal");
  if (in.aim->confidence < p.min_confidence) return no("classification not confident");
  if (in.confirmations < p.min_confirmations) return no("classification not confirmed");
  return {true, "clear"};
}

bool hostage_in_band(const InterlockInput& in, double left_col, double right_col, int min_area) {
  for (const vision::Blob& b : in.hostage_blobs) {
    if (b.area < min_area) continue;
    if (b.x + b.w > left_col && b.x < right_col) return true;
  }
  return false;
}
}  // namespace

InterlockVerdict check_shot(const InterlockParams& p, const InterlockInput& in) {
  const InterlockVerdict base = common_checks(p, in);
  if (!base.allowed) return base;
  const vision::Target& t = *in.aim;
  if (!(t.distance_m >= p.min_range_m)) return no("target too close or distance unknown");
  if (t.distance_m > p.max_range_m) return no("target out of sure range");
  if (t.x <= 0 || t.x + t.w >= in.camera->width_px) return no("target cut by the image border");
  const double gun_col = in.camera->cx();
  const double centre = t.x + t.w / 2.0;
  if (std::fabs(gun_col - centre) > p.centre_tolerance * t.w) return no("gun not on the target");
  const double band = p.band_factor * t.w;
  if (hostage_in_band(in, gun_col - band, gun_col + band, p.hostage_min_area)) return no("hostage near the line of fire");
  return {true, "clear"};
}

InterlockVerdict check_tackle(const InterlockParams& p, const InterlockInput& in) {
  const InterlockVerdict base = common_checks(p, in);
  if (!base.allowed) return base;
  const vision::Target& t = *in.aim;
  if (!(t.distance_m > 0)) return no("distance unknown");
  // The body's swept band at the target's distance, in pixels, plus the box.
  const double body_px = p.robot_width_m / std::max(t.distance_m, 0.05) * in.camera->focal_px();
  const double centre = t.x + t.w / 2.0;
  const double half = std::max(body_px, static_cast<double>(t.w)) * 0.5 + t.w;
  if (hostage_in_band(in, centre - half, centre + half, p.hostage_min_area)) return no("hostage in the tackle path");
  return {true, "clear"};
}

}  // namespace robocop::control
