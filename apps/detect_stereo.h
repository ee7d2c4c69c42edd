// `robocop detect LEFT --camera-right RIGHT`: the left image's targets also
// ranged by stereo (stereo/stereo_ranger.h) and fused with their
// known-height distances (stereo/fusion.h). The rig is the stereo
// calibration file's (--stereo-calib), else detect's own camera doubled: a
// parallel pair --baseline apart (the simulator's rig). Everything is checked
// before any output: the right image readable and of the left one's size,
// the calibration file parsed and of that size.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "robot/description.h"
#include "stereo/stereo_ranger.h"

namespace robocop::cli {

struct DetectStereoArgs {
  std::string right;          // --camera-right
  std::string stereo_calib;   // --stereo-calib
  double baseline_m = 0.06;   // --baseline, without --stereo-calib
};

class DetectStereo {
public:
  // `robot`: detect's camera for the left image (its size, mount, response).
  DetectStereo(const DetectStereoArgs& args, const robot::RobotDescription& robot, const cv::Mat& left,
               const std::string& left_name, const vision::ColourSet& colours, const vision::PerceptionOptions& po);
  // Ranges the pair; one JSON object per left target, in the ranger's order.
  nlohmann::json run();
  // The lines of the table for what run() found.
  void print(const nlohmann::json& ranged) const;

private:
  cv::Mat left_, right_;
  std::unique_ptr<stereo::StereoRanger> ranger_;
};

}  // namespace robocop::cli
