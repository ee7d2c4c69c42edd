#include "sim/camera_geometry.h"

#include <algorithm>
#include <numbers>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace robocop::sim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

// Headlight cone: full out to 70 % of the half-angle, smooth fade to zero at it.
double cone_factor(double angle_rad, double half_angle_rad) {
  const double inner = 0.7 * half_angle_rad;
  if (angle_rad <= inner) return 1.0;
  if (angle_rad >= half_angle_rad) return 0.0;
  const double x = (half_angle_rad - angle_rad) / (half_angle_rad - inner);  // 1 -> 0
  return x * x * (3.0 - 2.0 * x);
}

const Albedo& albedo_of(const Materials& m, TargetKind k) {
  return k == TargetKind::Criminal ? m.criminal : m.hostage;
}

}  // namespace

CameraGeometry::CameraGeometry(const World& world, const robot::CameraParams& camera, double eye_offset_m)
    : world_(world),
      camera_(camera),
      light_(world.arena().lighting),
      eye_offset_m_(eye_offset_m),
      width_(camera.width_px),
      height_(camera.height_px),
      lens_(robot::lens_of(camera)) {
  if (const auto why = robot::lens_issue(lens_)) throw std::invalid_argument("CameraRenderer: " + *why);
  tilt_rad_ = camera.tilt_deg * kDegToRad;
  const double ct = std::cos(tilt_rad_), st = std::sin(tilt_rad_);
  double azimuth_max;
  azimuth_range(ct, st, azimuth_min_, azimuth_max);
  bins_count_ = 3 * width_;
  azimuth_step_ = (azimuth_max - azimuth_min_) / (bins_count_ - 1);
  azimuth_min_ -= azimuth_step_ / 2;  // bin k covers [min + k·step, min + (k+1)·step)
  bins_.resize(static_cast<size_t>(bins_count_));
  bin_fwd_.resize(static_cast<size_t>(bins_count_));
  bin_left_.resize(static_cast<size_t>(bins_count_));
  for (int k = 0; k < bins_count_; ++k) {
    const double az = azimuth_min_ + (k + 0.5) * azimuth_step_;
    bin_fwd_[static_cast<size_t>(k)] = static_cast<float>(std::cos(az));
    bin_left_[static_cast<size_t>(k)] = static_cast<float>(std::sin(az));
  }
  build_rays();
  const auto& patches = world_.patches();
  wall_patches_.assign(world_.walls().size(), {});
  for (size_t i = 0; i < patches.size(); ++i)
    wall_patches_[static_cast<size_t>(patches[i].segment)].push_back(static_cast<int>(i));
}

void CameraGeometry::build_rays() {
  const double cx = lens_.cx, cy = lens_.cy;
  const double ct = std::cos(tilt_rad_), st = std::sin(tilt_rad_);
  const double half_angle = light_.headlight_half_angle_deg * kDegToRad;
  const double r_max = std::hypot(cx, cy);
  rays_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_));
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; ++u) {
      PixelRay& ray = rays_[static_cast<size_t>(v) * static_cast<size_t>(width_) + static_cast<size_t>(u)];
      const auto [xr, yd] = pixel_ray(u, v);
      const double fwd = ct - yd * st, left = -xr, up = -st - yd * ct;
      const double h = std::hypot(fwd, left);
      const double slope = up / h;
      ray.slope = static_cast<float>(slope);
      const double off_axis = std::acos(1.0 / std::sqrt(xr * xr + yd * yd + 1.0));
      const double cone = light_.headlight_intensity * cone_factor(off_axis, half_angle);
      const double r = std::hypot(u + 0.5 - cx, v + 0.5 - cy) / r_max;
      const double vignette = 1.0 - light_.vignetting * r * r;
      ray.gain = static_cast<float>(255.0 * vignette);
      ray.vertical_light = static_cast<float>(cone / std::pow(1.0 + slope * slope, 1.5));
      if (slope < 0) {
        const double t = camera_.height_m / -slope;
        ray.floor_dist = static_cast<float>(t);
        // Floor point relative to the axle centre, robot frame.
        ray.floor_x = static_cast<float>(camera_.forward_m + t * fwd / h);
        ray.floor_y = static_cast<float>(eye_offset_m_ + t * left / h);
        const double d = t * std::sqrt(1.0 + slope * slope);  // 3-D distance
        const double e_head = cone * camera_.height_m / (d * d * d);
        ray.floor_scale = static_cast<float>(255.0 * vignette * (light_.ambient + e_head));
        // The half vector is the way back to the eye: its cosine with the floor's normal is h / d.
        ray.floor_sheen = static_cast<float>(255.0 * vignette * light_.floor_sheen * cone / (d * d) *
                                             std::pow(camera_.height_m / d, light_.floor_shininess));
      } else {
        ray.floor_dist = kNoHit;
        ray.floor_x = ray.floor_y = 0;
        ray.floor_scale = ray.floor_sheen = 0;
      }
      const double az = std::atan2(left, fwd);
      const int bin = static_cast<int>(std::floor((az - azimuth_min_) / azimuth_step_));
      ray.bin = static_cast<std::uint16_t>(std::clamp(bin, 0, bins_count_ - 1));
    }
}

void CameraGeometry::azimuth_range(double ct, double st, double& lo, double& hi) const {
  // Reached on the image's border: at its corners for a pinhole, anywhere on
  // it through a distorting lens.
  lo = 1e9;
  hi = -1e9;
  for (int v = 0; v < height_; ++v)
    for (int u = 0; u < width_; u += (v == 0 || v == height_ - 1) ? 1 : std::max(1, width_ - 1)) {
      const auto [xr, yd] = pixel_ray(u, v);
      const double az = std::atan2(-xr, ct - yd * st);
      lo = std::min(lo, az);
      hi = std::max(hi, az);
    }
}

Vec2 CameraGeometry::eye_position(const Pose& pose) const {
  const Vec2 f = unit(pose.theta_rad), l{-f.y, f.x};
  return Vec2{pose.x_m, pose.y_m} + f * camera_.forward_m + l * eye_offset_m_;
}

std::optional<cv::Point2d> CameraGeometry::project(const Pose& pose, double x_m, double y_m,
                                                   double z_m) const {
  const Vec2 eye = eye_position(pose);
  const Vec2 f = unit(pose.theta_rad), l{-f.y, f.x};
  const Vec2 rel = Vec2{x_m, y_m} - eye;
  const double fr = dot(rel, f), lr = dot(rel, l), ur = z_m - camera_.height_m;
  const double ct = std::cos(tilt_rad_), st = std::sin(tilt_rad_);
  const double zc = fr * ct - ur * st;
  if (zc <= 1e-9) return std::nullopt;
  const double xr = -lr, yd = -fr * st - ur * ct;
  if (!lens_.distorted()) return cv::Point2d(lens_.cx + lens_.fx * xr / zc, lens_.cy + lens_.fy * yd / zc);
  const auto p = lens_.pixel_of_ray(xr / zc, yd / zc);
  return cv::Point2d(p[0], p[1]);
}

std::array<double, 2> CameraGeometry::pixel_ray(int u, int v) const {
  // The pixel's centre, through the lens (exactly (u + 0.5 − cx) / fx, … without distortion).
  const auto ray = lens_.ray_of_pixel(u + 0.5, v + 0.5);
  if (!ray) throw std::invalid_argument("CameraRenderer: a pixel's ray does not undistort");
  return *ray;
}

namespace {

// The camera's frame on the floor: forward f and left l unit vectors at `eye`.
struct EyeFrame {
  Vec2 eye, f, l;
  Vec2 to_local(Vec2 p) const {
    const Vec2 r = p - eye;
    return Vec2{dot(r, f), dot(r, l)};
  }
};

// Keeps the nearest kMaxCylindersPerBin hits of a bin, sorted by distance.
template <class Bin, class Hit>
void insert_cylinder(Bin& bh, const Hit& hit, int max_hits) {
  int pos = bh.cylinders;
  if (pos == max_hits) {
    if (hit.t >= bh.cyl[pos - 1].t) return;
    --pos;
  } else {
    ++bh.cylinders;
  }
  while (pos > 0 && bh.cyl[pos - 1].t > hit.t) {
    bh.cyl[pos] = bh.cyl[pos - 1];
    --pos;
  }
  bh.cyl[pos] = hit;
}

}  // namespace

void CameraGeometry::bin_range(double az_lo, double az_hi, int& k0, int& k1) const {
  k0 = std::max(0, static_cast<int>(std::floor((az_lo - azimuth_min_) / azimuth_step_)));
  k1 = std::min(bins_count_ - 1, static_cast<int>(std::floor((az_hi - azimuth_min_) / azimuth_step_)));
}

void CameraGeometry::cast_bins(const Pose& pose, const std::vector<TargetInstance>& targets) {
  for (BinHits& b : bins_) {
    b.wall_t = kNoHit;
    b.wall = -1;
    b.cylinders = 0;
  }
  const Vec2 f = unit(pose.theta_rad);
  const EyeFrame frame{eye_position(pose), f, {-f.y, f.x}};
  const auto& walls = world_.walls();
  for (size_t w = 0; w < walls.size(); ++w) cast_wall(walls[w], static_cast<std::int32_t>(w), frame.to_local(walls[w].a),
                                                      frame.to_local(walls[w].b), frame.f, frame.l);
  for (size_t i = 0; i < targets.size(); ++i) cast_cylinder(targets[i], i, frame.to_local(targets[i].position_m));
}

void CameraGeometry::cast_wall(const WallSegment& wall, std::int32_t w, Vec2 a, Vec2 b, Vec2 f, Vec2 l) {
  constexpr double kNear = 0.01;  // [m] the part of a wall nearer than this to the eye plane is clipped
  if (a.x < kNear && b.x < kNear) return;
  // Clip the part behind the camera (forward < kNear).
  Vec2 ca = a, cb = b;
  if (ca.x < kNear) ca = a + (b - a) * ((kNear - a.x) / (b.x - a.x));
  if (cb.x < kNear) cb = b + (a - b) * ((kNear - b.x) / (a.x - b.x));
  double az0 = std::atan2(ca.y, ca.x), az1 = std::atan2(cb.y, cb.x);
  if (az0 > az1) std::swap(az0, az1);
  int k0, k1;
  bin_range(az0, az1, k0, k1);
  const Vec2 e = b - a;
  const double len = norm(e);
  // Walls are one-sided: seen only from inside their room (joined rooms
  // share a wall line, and the shared segments must not fight).
  const Vec2 inward = inward_normal(wall.side);
  const Vec2 n{dot(inward, f), dot(inward, l)};
  for (int k = k0; k <= k1; ++k) {
    const Vec2 d{bin_fwd_[static_cast<size_t>(k)], bin_left_[static_cast<size_t>(k)]};
    // Solve a + s·e = t·d.
    const double den = cross(d, e);
    if (std::fabs(den) < 1e-12 || dot(d, n) >= 0) continue;
    const double t = cross(a, e) / den;
    const double s = cross(a, d) / den;
    if (t <= 0 || s < 0 || s > 1) continue;
    BinHits& bh = bins_[static_cast<size_t>(k)];
    if (t < bh.wall_t) {
      bh.wall_t = static_cast<float>(t);
      bh.wall_u = static_cast<float>(s * len);
      bh.wall = w;
      bh.wall_light = static_cast<float>(std::fabs(dot(d, n)) / (t * t));
    }
  }
}

void CameraGeometry::cast_cylinder(const TargetInstance& target, size_t i, Vec2 c) {
  const double r = world_.arena().target_diameter_m / 2;
  const double dist = norm(c);
  if (c.x < -r || dist <= r + 1e-6) return;
  const double centre_az = std::atan2(c.y, c.x), half = std::asin(r / dist);
  int k0, k1;
  bin_range(centre_az - half, centre_az + half, k0, k1);
  const float top =
      static_cast<float>(target.fallen ? world_.arena().target_diameter_m : world_.arena().target_height_m);
  for (int k = k0; k <= k1; ++k) {
    const Vec2 d{bin_fwd_[static_cast<size_t>(k)], bin_left_[static_cast<size_t>(k)]};
    const double along = dot(c, d);
    const double perp2 = dist * dist - along * along;
    if (perp2 >= r * r || along <= 0) continue;
    const double t = along - std::sqrt(r * r - perp2);
    if (t <= 0) continue;
    const double cos_in = std::sqrt(1.0 - perp2 / (r * r));
    const CylinderHit hit{static_cast<float>(t), static_cast<float>(cos_in / (t * t)), top, static_cast<float>(cos_in),
                          static_cast<std::uint16_t>(i)};
    insert_cylinder(bins_[static_cast<size_t>(k)], hit, kMaxCylindersPerBin);
  }
}

float CameraGeometry::highlight(float gain, float vertical_light, const CylinderHit& hit) const {
  // Headlight irradiance facing the light (cos(incidence) / t² over its cosine) times cos^shininess.
  const float facing = vertical_light * hit.light / std::max(hit.cos_in, 1e-3f);
  return gain * static_cast<float>(light_.specular) * facing * std::pow(hit.cos_in, static_cast<float>(light_.shininess));
}

int CameraGeometry::shade_vertical(const PixelRay& ray, const BinHits& bh, const std::vector<TargetInstance>& targets,
                                   float* lum) const {
  const Materials& mat = world_.materials();
  const float cam_h = static_cast<float>(camera_.height_m);
  const float ambient = static_cast<float>(light_.ambient);
  const float limit = std::min(ray.floor_dist, bh.wall_t);
  for (int c = 0; c < bh.cylinders; ++c) {
    const CylinderHit& hit = bh.cyl[c];
    if (hit.t >= limit) break;
    if (cam_h + ray.slope * hit.t > hit.top_z) continue;
    const Albedo& al = albedo_of(mat, targets[hit.target].kind);
    const float e = ray.gain * (ambient + ray.vertical_light * hit.light);
    for (size_t ch = 0; ch < 3; ++ch) lum[ch] = al[ch] * e * static_cast<float>(light_.colour_cast[ch]);
    if (targets[hit.target].glossy) {
      const float spec = highlight(ray.gain, ray.vertical_light, hit);
      for (size_t ch = 0; ch < 3; ++ch) lum[ch] += spec * static_cast<float>(light_.colour_cast[ch]);
    }
    return 1 + hit.target;
  }
  if (!(bh.wall_t < ray.floor_dist)) return -1;
  const float z = cam_h + ray.slope * bh.wall_t;
  if (z > static_cast<float>(world_.arena().wall_height_m)) return -1;
  const Albedo* al = world_.walls()[static_cast<size_t>(bh.wall)].material == WallMaterial::DoorFrame ? &mat.door_frame
                                                                                                    : &mat.wall;
  bool emissive = false;
  for (int pi : wall_patches_[static_cast<size_t>(bh.wall)]) {
    const PlacedPatch& p = world_.patches()[static_cast<size_t>(pi)];
    if (bh.wall_u < p.u0_m || bh.wall_u > p.u1_m || z < p.z0_m || z > p.z1_m) continue;
    if (p.kind == PatchKind::RedLight) emissive = true;
    al = p.kind == PatchKind::GreenPatch ? &mat.green_patch : &mat.red_patch;
  }
  if (emissive) {
    for (size_t ch = 0; ch < 3; ++ch) lum[ch] = mat.red_light_dn[ch] * ray.gain * (1.0f / 255.0f);
    return 0;
  }
  const float e = ray.gain * (ambient + ray.vertical_light * bh.wall_light);
  for (size_t ch = 0; ch < 3; ++ch) lum[ch] = (*al)[ch] * e * static_cast<float>(light_.colour_cast[ch]);
  return 0;
}

}  // namespace robocop::sim
