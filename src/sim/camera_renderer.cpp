#include "sim/camera_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/multiversion.h"

namespace robocop::sim {

CameraRenderer::CameraRenderer(const World& world, const robot::CameraParams& camera, double eye_offset_m)
    : geo_(world, camera, eye_offset_m),
      nearest_(geo_.bins().size()),
      surfaces_(geo_.bins().size()),
      reflect_(static_cast<size_t>(camera.width_px)),
      world_x_(static_cast<size_t>(camera.width_px)),
      world_y_(static_cast<size_t>(camera.width_px)),
      floor_dist_row_(static_cast<size_t>(camera.width_px)),

      cells_(static_cast<size_t>(camera.width_px)),
      eye_offset_m_(eye_offset_m),
      luminance_(static_cast<size_t>(camera.width_px) * 3),
      sensor_(camera, world.arena().lighting) {
  const auto& rays = geo_.rays();
  const size_t n = rays.size();
  pinhole_ = !geo_.lens().distorted();
  bin_.resize(n);
  floor_scale_.resize(n);
  // Without a sheen (the classic look) one row of zeros serves every row: no table to stream.
  sheen_ = geo_.light().floor_sheen > 0.0;
  floor_sheen_.assign(sheen_ ? n : static_cast<size_t>(geo_.width()), 0.0f);
  upright_.resize(n);
  if (!pinhole_)
    for (auto* a : {&floor_dist_, &floor_x_, &floor_y_}) a->resize(n);
  for (size_t i = 0; i < n; ++i) {
    bin_[i] = rays[i].bin;
    floor_scale_[i] = rays[i].floor_scale;
    if (sheen_) floor_sheen_[i] = rays[i].floor_sheen;
    upright_[i] = {rays[i].slope, rays[i].gain, rays[i].vertical_light};
    if (pinhole_) continue;
    floor_dist_[i] = rays[i].floor_dist;
    floor_x_[i] = rays[i].floor_x;
    floor_y_[i] = rays[i].floor_y;
  }
  if (pinhole_) pinhole_rows();
  for (size_t ch = 0; ch < 3; ++ch) cast_[ch] = static_cast<float>(geo_.light().colour_cast[ch]);
  ambient_ = static_cast<float>(geo_.light().ambient);
}

void CameraRenderer::pinhole_rows() {
  // Pixel (u, v)'s ray through a pinhole: x right = (u + 0.5 - cx) / fx, y down = (v + 0.5 - cy) / fy;
  // forward ct - y st, left -x, up -st - y ct. Up is the same along a row, so the floor is k = h / -up
  // ahead per metre of the ray's horizontal travel: at forward_m + k fwd, eye_offset - k x, distance k |(fwd, x)|.
  const robot::Lens& lens = geo_.lens();
  const robot::CameraParams& cam = geo_.camera();
  const double ct = std::cos(cam.tilt_deg * std::numbers::pi / 180.0), st = std::sin(cam.tilt_deg * std::numbers::pi / 180.0);
  column_x_.resize(static_cast<size_t>(geo_.width()));
  for (int u = 0; u < geo_.width(); ++u) column_x_[static_cast<size_t>(u)] = static_cast<float>((u + 0.5 - lens.cx) / lens.fx);
  rows_.resize(static_cast<size_t>(geo_.height()));
  for (int v = 0; v < geo_.height(); ++v) {
    const double y = (v + 0.5 - lens.cy) / lens.fy, fwd = ct - y * st, up = -st - y * ct;
    const double k = up < 0.0 ? cam.height_m / -up : -1.0;
    rows_[static_cast<size_t>(v)] = {static_cast<float>(k), static_cast<float>(fwd * fwd),
                                     static_cast<float>(cam.forward_m + k * fwd), static_cast<float>(eye_offset_m_)};
  }
}

void CameraRenderer::cast_surfaces(const std::vector<TargetInstance>& targets) {
  const World& world = geo_.world();
  const Materials& mat = world.materials();
  const auto& bins = geo_.bins();
  const float wall_h = static_cast<float>(world.arena().wall_height_m);
  for (size_t k = 0; k < bins.size(); ++k) {
    const CameraGeometry::BinHits& b = bins[k];
    BinSurfaces& out = surfaces_[k];
    out.count = 0;
    for (int c = 0; c < b.cylinders && b.cyl[c].t < b.wall_t; ++c) {  // the wall hides those behind it
      const CameraGeometry::CylinderHit& hit = b.cyl[c];
      const TargetInstance& target = targets[hit.target];
      out.s[out.count++] = {hit.t, hit.top_z, hit.light, target.kind == TargetKind::Criminal ? &mat.criminal : &mat.hostage,
                            &hit, static_cast<std::uint8_t>(1 + hit.target), target.glossy, false};
    }
    if (b.wall >= 0) {
      const auto w = static_cast<size_t>(b.wall);
      bool patched = false;
      for (int pi : geo_.wall_patches()[w]) {
        const PlacedPatch& p = world.patches()[static_cast<size_t>(pi)];
        patched = patched || (b.wall_u >= p.u0_m && b.wall_u <= p.u1_m);
      }
      out.s[out.count++] = {b.wall_t, wall_h, b.wall_light,
                            world.walls()[w].material == WallMaterial::DoorFrame ? &mat.door_frame : &mat.wall,
                            nullptr, 0, false, patched};
    }
    nearest_[k] = out.count > 0 ? out.s[0].t : kNoHit;
  }
}

int CameraRenderer::shade_vertical(size_t i, int u, float floor_dist, const std::vector<TargetInstance>& targets,
                                   float* lum) const {
  const BinSurfaces& b = surfaces_[bin_[i]];
  const UprightRay& ray = upright_[i];
  const float cam_h = static_cast<float>(geo_.camera().height_m);
  for (int j = 0; j < b.count; ++j) {
    const Surface& x = b.s[j];
    if (x.t >= floor_dist) break;
    if (cam_h + ray.slope * x.t > x.top_z) continue;
    if (x.patched) return geo_.shade_vertical(geo_.rays()[i], geo_.bins()[bin_[i]], targets, lum + 3 * u);
    const float e = ray.gain * (ambient_ + ray.vertical_light * x.light);
    for (size_t ch = 0; ch < 3; ++ch) lum[3 * u + static_cast<int>(ch)] = (*x.albedo)[ch] * e * cast_[ch];
    if (x.glossy) {
      const float spec = geo_.highlight(ray.gain, ray.vertical_light, *x.hit);
      for (int ch = 0; ch < 3; ++ch) lum[3 * u + ch] += spec * cast_[ch];
    }
    return x.label;
  }
  return -1;
}

ROBOCOP_MULTIVERSION
void CameraRenderer::floor_points(int v, const Pose& pose) {
  const float fc = static_cast<float>(std::cos(pose.theta_rad)), fs = static_cast<float>(std::sin(pose.theta_rad));
  const float px = static_cast<float>(pose.x_m), py = static_cast<float>(pose.y_m);
  const int width = geo_.width();
  float* __restrict wx = world_x_.data();
  float* __restrict wy = world_y_.data();
  float* __restrict fd = floor_dist_row_.data();
  if (pinhole_) {
    const PinholeRow& r = rows_[static_cast<size_t>(v)];
    const float* __restrict x = column_x_.data();
    const float ahead_x = px + fc * r.floor_x, ahead_y = py + fs * r.floor_x;
    const float k = r.k, fwd2 = r.fwd2, eye = r.eye_offset;
    for (int u = 0; u < width; ++u) {
      const float left = eye - k * x[u];  // the floor point's left of the axle [m]
      wx[u] = ahead_x - fs * left;
      wy[u] = ahead_y + fc * left;
      fd[u] = k * std::sqrt(fwd2 + x[u] * x[u]);
    }
    if (k <= 0.0f) std::fill(fd, fd + width, kNoHit);  // the row looks above the horizon
  } else {
    const size_t row = static_cast<size_t>(v) * static_cast<size_t>(width);
    const float *fx = &floor_x_[row], *fy = &floor_y_[row];
    for (int u = 0; u < width; ++u) {
      wx[u] = px + fc * fx[u] - fs * fy[u];
      wy[u] = py + fs * fx[u] + fc * fy[u];
    }
    std::copy(&floor_dist_[row], &floor_dist_[row] + width, fd);
  }
  geo_.world().floor().levels(wx, wy, width, 1.0f / 255.0f, cells_.data(), reflect_.data());
}

void CameraRenderer::classify_row(int v, const std::vector<TargetInstance>& targets, std::uint8_t* labels) {
  const float sky = geo_.world().materials().sky * ambient_;
  const int width = geo_.width();
  const size_t row = static_cast<size_t>(v) * static_cast<size_t>(width);
  const float* fd = floor_dist_row_.data();
  float* lum = luminance_.data();
  if (labels) std::fill(labels, labels + width, std::uint8_t{0});
  const std::uint16_t* bin = &bin_[row];
  for (int u = 0; u < width; ++u) {
    if (fd[u] <= nearest_[bin[u]] && fd[u] < kNoHit) continue;  // the floor (most pixels): reflect_ has it
    const int hit = shade_vertical(row + static_cast<size_t>(u), u, fd[u], targets, lum);
    if (hit > 0 && labels) labels[u] = static_cast<std::uint8_t>(hit);
    if (hit < 0 && !(fd[u] < kNoHit)) {  // over every surface, to the sky
      const float e = sky * upright_[row + static_cast<size_t>(u)].gain;
      for (int ch = 0; ch < 3; ++ch) lum[3 * u + ch] = e * cast_[ch];
    }
  }
}

ROBOCOP_MULTIVERSION
void CameraRenderer::light_floor(int v) {
  const int width = geo_.width();
  const size_t row = static_cast<size_t>(v) * static_cast<size_t>(width);
  const float* __restrict scale = &floor_scale_[row];
  const float* __restrict sheen = &floor_sheen_[sheen_ ? row : 0];
  const float* __restrict reflect = reflect_.data();
  float* __restrict lum = luminance_.data();
  const float c0 = cast_[0], c1 = cast_[1], c2 = cast_[2];
  // Every pixel as if it saw the floor; classify_row then overwrites the others.
  for (int u = 0; u < width; ++u) {
    const float e = reflect[u] * scale[u] + sheen[u];
    lum[3 * u] = e * c0;
    lum[3 * u + 1] = e * c1;
    lum[3 * u + 2] = e * c2;
  }
}

void CameraRenderer::render(const Pose& pose, const std::vector<TargetInstance>& targets, Rng& rng,
                            cv::Mat& bgr, cv::Mat* labels, double yaw_rate_radps) {
  const int w = geo_.width(), h = geo_.height();
  if (bgr.rows != h || bgr.cols != w || bgr.type() != CV_8UC3) bgr.create(h, w, CV_8UC3);
  if (labels && (labels->rows != h || labels->cols != w || labels->type() != CV_8UC1)) labels->create(h, w, CV_8UC1);
  geo_.cast_bins(pose, targets);
  cast_surfaces(targets);
  for (int v = 0; v < h; ++v) {
    floor_points(v, pose);
    light_floor(v);
    classify_row(v, targets, labels ? labels->ptr<std::uint8_t>(v) : nullptr);
    sensor_.quantise_row(luminance_.data(), sensor_.noise_row(rng), bgr.ptr<std::uint8_t>(v), w * 3);
  }
  sensor_.end_frame(static_cast<long>(w) * h);
  sensor_.finish(bgr, yaw_rate_radps, geo_.focal_px());
}

}  // namespace robocop::sim
