#include "eval/stereo_eval.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot/lens.h"
#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"
#include "stereo/stereo_calibration.h"
#include "vision/colour_model.h"

namespace robocop::eval {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRoomWidthM = 6.0, kRoomDepthM = 4.0;  // room for 3.5 m ahead and the field's width
constexpr double kEyeFromWallM = 0.3;        // [m] the robot's eyes this far from the west wall
constexpr double kWallClearanceM = 0.25;     // [m] a cylinder's axis at least this far inside the walls
constexpr double kFieldMarginDeg = 3.0;      // [deg] a cylinder's silhouette this far inside the field's edge
constexpr double kSeparationMarginDeg = 2.0; // [deg] between two silhouettes in either eye: no overlap
constexpr int kTriesPerTarget = 200;         // placements tried before a frame takes fewer cylinders
constexpr double kMadToSigma = 1.4826;       // σ of a normal distribution per median absolute deviation
constexpr double kGlossyChance = 0.25;

struct Scene {
  sim::Pose pose;
  std::vector<sim::TargetInstance> targets;
  std::vector<double> forward_m, left_m;  // each cylinder's axis from the rig's centre
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

double robust_sigma(const std::vector<double>& v) {
  const double m = median(v);
  std::vector<double> dev;
  for (double x : v) dev.push_back(std::abs(x - m));
  return kMadToSigma * median(dev);
}

// A cylinder's bearing seen from an eye `eye_left_m` left of the rig's centre, and its half-width [rad].
double bearing(double fwd, double left, double eye_left_m) { return std::atan2(left - eye_left_m, fwd); }

bool fits(const Scene& s, double fwd, double left, double radius, double half_fov, double baseline) {
  for (const double eye : {baseline / 2, -baseline / 2}) {
    const double b = bearing(fwd, left, eye), half = std::asin(radius / std::hypot(fwd, left - eye));
    if (std::abs(b) + half > half_fov - kFieldMarginDeg * kDeg) return false;
    for (std::size_t i = 0; i < s.forward_m.size(); ++i) {
      const double bi = bearing(s.forward_m[i], s.left_m[i], eye);
      const double hi = std::asin(radius / std::hypot(s.forward_m[i], s.left_m[i] - eye));
      if (std::abs(b - bi) < half + hi + kSeparationMarginDeg * kDeg) return false;
    }
  }
  return true;
}

Scene draw_scene(const sim::Arena& arena, const robot::CameraParams& cam, const StereoEvalOptions& o, Rng& rng,
                 int count) {
  const sim::Room& room = arena.rooms.front();
  Scene s;
  const double yaw = rng.uniform(-o.max_yaw_deg, o.max_yaw_deg) * kDeg;
  const double eye_x = room.origin_m.x + kEyeFromWallM, eye_y = room.origin_m.y + room.size_m.y / 2;
  s.pose = sim::Pose{eye_x - cam.forward_m * std::cos(yaw), eye_y - cam.forward_m * std::sin(yaw), yaw};
  const double half_fov = std::atan(cam.width_px / 2.0 / robot::lens_of(cam).fx);
  const double radius = arena.target_diameter_m / 2;
  const Vec2 f = unit(yaw), l{-f.y, f.x};
  for (int k = 0, tries = 0; k < count && tries < kTriesPerTarget * count; ++tries) {
    const double fwd = rng.uniform(o.min_distance_m, o.max_distance_m);
    const double left = fwd * std::tan(rng.uniform(-half_fov, half_fov));
    const Vec2 p = Vec2{eye_x, eye_y} + f * fwd + l * left;
    if (p.x < room.origin_m.x + kWallClearanceM || p.x > room.origin_m.x + room.size_m.x - kWallClearanceM ||
        p.y < room.origin_m.y + kWallClearanceM || p.y > room.origin_m.y + room.size_m.y - kWallClearanceM)
      continue;
    if (!fits(s, fwd, left, radius, half_fov, o.baseline_m)) continue;
    const auto kind = rng.chance(0.5) ? sim::TargetKind::Criminal : sim::TargetKind::Hostage;
    s.targets.push_back({p, kind, false, rng.chance(kGlossyChance)});
    s.forward_m.push_back(fwd);
    s.left_m.push_back(left);
    ++k;
  }
  return s;
}

// The label (1 + cylinder) covering most of a box, 0 if none.
int label_of(const cv::Mat& labels, int x, int y, int w, int h, int n) {
  std::vector<int> count(static_cast<std::size_t>(n) + 1, 0);
  const cv::Rect box = cv::Rect(x, y, w, h) & cv::Rect(0, 0, labels.cols, labels.rows);
  for (int v = box.y; v < box.y + box.height; ++v) {
    const std::uint8_t* row = labels.ptr<std::uint8_t>(v);
    for (int u = box.x; u < box.x + box.width; ++u)
      if (row[u] > 0 && row[u] <= n) ++count[row[u]];
  }
  const auto best = std::max_element(count.begin() + 1, count.end());
  return *best > 0 ? static_cast<int>(best - count.begin()) : 0;
}

robot::RobotDescription eval_robot(const sim::Arena& arena, const StereoEvalOptions& o) {
  robot::RobotDescription robot = sim::robot_as_run(arena);
  robot.camera.width_px = o.width_px;
  robot.camera.height_px = o.height_px;
  robot.camera.stereo = true;
  robot.camera.baseline_m = o.baseline_m;
  return robot;
}

}  // namespace

namespace {

struct Frame {
  cv::Mat left, right, left_labels, right_labels;
};

StereoSample sample_of(const stereo::RangedTarget* t, const stereo::StereoRanger& ranger, const Frame& frame,
                       const Scene& s, std::size_t i, const StereoEvalOptions& o) {
  StereoSample out;
  out.truth_m = s.forward_m[i];
  if (!t) return out;
  out.detected = true;
  out.why = t->why;
  const stereo::Estimate mono = stereo::mono_estimate(t->target, o.known_height_sigma_per_m);
  out.mono = mono.valid;
  out.mono_m = mono.value;
  if (t->ranged) {
    const vision::Target& r = ranger.right_targets()[static_cast<std::size_t>(t->right)];
    out.wrong_match = label_of(frame.right_labels, r.x, r.y, r.w, r.h, static_cast<int>(s.targets.size())) !=
                      static_cast<int>(i) + 1;
    out.ranged = true;
    out.stereo_m = t->forward_m;
    out.sigma_stereo_m = t->sigma_forward_m;
    // The axis at the triangulated point's height, in the left camera's frame.
    const double tilt = ranger.perception(stereo::Side::Left).camera().tilt_deg * kDeg;
    const double up = -std::sin(tilt) * t->p_m.z - std::cos(tilt) * t->p_m.y;
    const double z_true = s.forward_m[i] * std::cos(tilt) - up * std::sin(tilt);
    out.disparity_error_px = t->disparity_px - ranger.rig().baseline_m() * ranger.rig().focal_px() / z_true;
  }
  const stereo::Estimate fused =
      stereo::fuse(out.ranged ? stereo::Estimate{true, out.stereo_m, out.sigma_stereo_m} : stereo::Estimate{}, mono);
  out.fused_m = fused.value;
  return out;
}

void add_frame(stereo::StereoRanger& ranger, const Frame& frame, const Scene& s, const StereoEvalOptions& o,
               StereoEvalResult& r) {
  const auto ranged = ranger.process(frame.left, frame.right);
  const int n = static_cast<int>(s.targets.size());
  std::vector<const stereo::RangedTarget*> of(s.targets.size(), nullptr);
  for (const stereo::RangedTarget& t : ranged) {
    const int label = label_of(frame.left_labels, t.target.x, t.target.y, t.target.w, t.target.h, n);
    if (label == 0) continue;
    const stereo::RangedTarget*& best = of[static_cast<std::size_t>(label - 1)];
    if (!best || t.target.area > best->target.area) best = &t;
  }
  for (std::size_t i = 0; i < s.targets.size(); ++i) r.samples.push_back(sample_of(of[i], ranger, frame, s, i, o));
}

double pct(double estimate, double truth) { return 100.0 * std::abs(estimate - truth) / truth; }

double rms(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x * x;
  return v.empty() ? std::nan("") : std::sqrt(sum / static_cast<double>(v.size()));
}

void summarise(StereoEvalResult& r) {
  const StereoEvalOptions& o = r.options;
  std::vector<double> disparity, mono_log;
  for (const StereoSample& s : r.samples) {
    r.detected += s.detected;
    r.ranged += s.ranged;
    r.wrong_matches += s.wrong_match;
    if (s.ranged && !s.wrong_match) disparity.push_back(s.disparity_error_px);
    if (s.mono) mono_log.push_back(std::log(s.mono_m / s.truth_m) / s.truth_m);
  }
  r.disparity_sigma_px = robust_sigma(disparity);
  std::vector<double> all_st, all_mo, all_fu;
  for (const StereoSample& s : r.samples)
    if (s.ranged && s.mono) {
      all_st.push_back(pct(s.stereo_m, s.truth_m));
      all_mo.push_back(pct(s.mono_m, s.truth_m));
      all_fu.push_back(pct(s.fused_m, s.truth_m));
    }
  r.both_n = static_cast<double>(all_st.size());
  r.median_stereo_pct = median(all_st);
  r.median_mono_pct = median(all_mo);
  r.median_fused_pct = median(all_fu);
  r.rms_stereo_pct = rms(all_st);
  r.rms_mono_pct = rms(all_mo);
  r.rms_fused_pct = rms(all_fu);
  r.known_height_sigma_per_m = robust_sigma(mono_log);
  for (double lo = o.min_distance_m; lo < o.max_distance_m - 1e-9; lo += o.bin_m) {
    StereoBin b;
    b.lo_m = lo;
    b.hi_m = std::min(lo + o.bin_m, o.max_distance_m);
    std::vector<double> st, bs, bm, bf;
    for (const StereoSample& s : r.samples) {
      if (s.truth_m < b.lo_m || s.truth_m >= b.hi_m) continue;
      if (s.ranged) st.push_back(pct(s.stereo_m, s.truth_m));
      if (s.ranged && s.mono) {
        bs.push_back(pct(s.stereo_m, s.truth_m));
        bm.push_back(pct(s.mono_m, s.truth_m));
        bf.push_back(pct(s.fused_m, s.truth_m));
      }
    }
    b.stereo_n = static_cast<int>(st.size());
    b.both_n = static_cast<int>(bs.size());
    b.stereo_pct = median(st);
    b.both_stereo_pct = median(bs);
    b.both_mono_pct = median(bm);
    b.both_fused_pct = median(bf);
    r.bins.push_back(b);
  }
}

}  // namespace

namespace {

// The eval's room, robot and eyes; scenes drawn from one generator.
class SceneSource {
public:
  explicit SceneSource(const StereoEvalOptions& o)
      : o_(o), world_(room(o.seed)), robot_(eval_robot(world_.arena(), o)),
        left_eye_(world_, robot_.camera, o.baseline_m / 2), right_eye_(world_, robot_.camera, -o.baseline_m / 2),
        rng_(o.seed ^ 0x73746572656fULL) {}  // "stereo"

  const robot::RobotDescription& robot() const { return robot_; }
  Scene next(int count, Frame& frame) {
    Scene s = draw_scene(world_.arena(), robot_.camera, o_, rng_, count);
    left_eye_.render(s.pose, s.targets, rng_, frame.left, &frame.left_labels);
    right_eye_.render(s.pose, s.targets, rng_, frame.right, &frame.right_labels);
    return s;
  }

private:
  static sim::Arena room(std::uint64_t seed) {
    sim::GeneratorOptions go;
    go.rooms = 1;
    go.room_width_m = kRoomWidthM;
    go.room_depth_m = kRoomDepthM;
    sim::Arena arena = sim::generate_arena(seed, go);
    arena.rooms.front().targets.clear();
    return arena;
  }

  const StereoEvalOptions& o_;
  sim::World world_;
  robot::RobotDescription robot_;
  sim::CameraRenderer left_eye_, right_eye_;
  Rng rng_;
};

}  // namespace

StereoEvalResult run_stereo_eval(const StereoEvalOptions& o) {
  SceneSource scenes(o);
  stereo::StereoRanger ranger(stereo::rig_of_camera(scenes.robot().camera), scenes.robot(), vision::default_colours(),
                              {}, o.stereo);
  StereoEvalResult r;
  r.options = o;
  r.rig = ranger.rig().calibration();
  Frame frame;
  while (static_cast<int>(r.samples.size()) < o.targets) {
    const Scene s = scenes.next(std::min(o.per_frame, o.targets - static_cast<int>(r.samples.size())), frame);
    add_frame(ranger, frame, s, o, r);
    if (r.frames++ == 0) {
      r.first_left = frame.left.clone();
      r.first_right = frame.right.clone();
    }
  }
  summarise(r);
  return r;
}

StereoPairFrames render_stereo_pairs(const StereoEvalOptions& o, int count) {
  SceneSource scenes(o);
  StereoPairFrames out{scenes.robot(), stereo::rig_of_camera(scenes.robot().camera), {}, {}};
  Frame frame;
  for (int i = 0; i < count; ++i) {
    scenes.next(o.per_frame, frame);
    out.left.push_back(frame.left.clone());
    out.right.push_back(frame.right.clone());
  }
  return out;
}

double stereo_median_error_pct(const StereoEvalResult& r, double at_m, double half_m) {
  std::vector<double> e;
  for (const StereoSample& s : r.samples)
    if (s.ranged && std::abs(s.truth_m - at_m) <= half_m) e.push_back(pct(s.stereo_m, s.truth_m));
  return median(e);
}

}  // namespace robocop::eval
