#include "apps/detect_stereo.h"

#include <cmath>
#include <cstdio>

#include "common/errors.h"
#include "stereo/fusion.h"
#include "stereo/stereo_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

constexpr double kMaxBaselineM = 1.0;  // [m] a robot's eyes are closer

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }
double rounded(double v) { return std::round(v * 10000.0) / 10000.0; }

stereo::StereoCalibration rig_of(const DetectStereoArgs& a, const robot::RobotDescription& robot, const cv::Mat& left) {
  if (a.stereo_calib.empty()) {
    if (!(a.baseline_m > 0.0 && a.baseline_m <= kMaxBaselineM))
      throw InputError("--baseline: got " + std::to_string(a.baseline_m) + ", expected (0, 1] m");
    robot::CameraParams camera = robot.camera;
    camera.baseline_m = a.baseline_m;
    return stereo::rig_of_camera(camera);
  }
  const stereo::StereoCalibration c = stereo::load_stereo_calibration(a.stereo_calib);
  if (c.width_px != left.cols || c.height_px != left.rows)
    throw InputError(a.stereo_calib + ": the calibration is of " + size_text(c.width_px, c.height_px) +
                     " images, the pair's are " + size_text(left.cols, left.rows));
  return c;
}

}  // namespace

DetectStereo::DetectStereo(const DetectStereoArgs& a, const robot::RobotDescription& robot, const cv::Mat& left,
                           const std::string& left_name, const vision::ColourSet& colours,
                           const vision::PerceptionOptions& po)
    : left_(left), right_(vision::load_bgr_image(a.right)) {
  if (right_.size() != left_.size())
    throw InputError(a.right + ": the image is " + size_text(right_.cols, right_.rows) + ", the left one (" +
                     left_name + ") is " + size_text(left_.cols, left_.rows) + ": a stereo pair is of one size");
  robot::RobotDescription r = robot;
  r.camera.stereo = true;
  const stereo::StereoCalibration rig = rig_of(a, r, left_);
  r.camera.baseline_m = rig.baseline_m();
  ranger_ = std::make_unique<stereo::StereoRanger>(rig, r, colours, po);
}

nlohmann::json DetectStereo::run() {
  nlohmann::json out = nlohmann::json::array();
  for (const stereo::RangedTarget& t : ranger_->process(left_, right_)) {
    nlohmann::json j = {{"number", t.target.number}, {"kind", vision::class_name(t.target.kind)}, {"ranged", t.ranged}};
    const stereo::Estimate mono = stereo::mono_estimate(t.target);
    const stereo::Estimate s = t.ranged ? stereo::Estimate{true, t.forward_m, t.sigma_forward_m} : stereo::Estimate{};
    const stereo::Estimate fused = stereo::fuse(s, mono);
    if (t.ranged) j.update({{"stereo_m", rounded(t.forward_m)}, {"sigma_stereo_m", rounded(t.sigma_forward_m)}});
    else j["why"] = t.why;
    if (fused.valid) j.update({{"fused_m", rounded(fused.value)}, {"sigma_fused_m", rounded(fused.sigma)}});
    out.push_back(j);
  }
  return out;
}

void DetectStereo::print(const nlohmann::json& ranged) const {
  for (const nlohmann::json& j : ranged) {
    const std::string head = "  stereo " + std::to_string(j["number"].get<int>()) + " " + j["kind"].get<std::string>();
    if (!j["ranged"].get<bool>()) {
      std::printf("%s: unranged (%s)\n", head.c_str(), j["why"].get<std::string>().c_str());
      continue;
    }
    std::printf("%s: %.3f m (sigma %.3f)", head.c_str(), j["stereo_m"].get<double>(), j["sigma_stereo_m"].get<double>());
    if (j.contains("fused_m"))
      std::printf(", fused with the known height %.3f m (sigma %.3f)", j["fused_m"].get<double>(),
                  j["sigma_fused_m"].get<double>());
    std::printf("\n");
  }
}

}  // namespace robocop::cli
