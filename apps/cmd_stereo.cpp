// `robocop stereo`: where each target of a stereo pair stands, in metres
// (stereo/stereo_ranger.h), as a table or JSON, and the annotated pair
// (stereo/stereo_overlay.h: rectified side by side, epipolar lines, matches).
//
//   robocop stereo left.png right.png --calib stereo.yaml [--json] [--out pair.png]
//
// Bad input exits 2 before anything is written, naming what was wrong: an
// unreadable image, a pair of different sizes, a calibration file that does
// not parse, a calibration of another image size than the pair's, a robot
// file that does not parse, an output that cannot be written.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "config/robot_file.h"
#include "stereo/stereo_file.h"
#include "stereo/stereo_overlay.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

struct StereoArgs {
  std::string left, right, calib, robot, colours, out;
  std::string response = "srgb";
  bool json = false;
};

std::string size_text(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

double rounded(double v, double per) { return std::round(v * per) / per; }

nlohmann::json target_json(const stereo::RangedTarget& t) {
  nlohmann::json j = {{"number", t.target.number},
                      {"kind", vision::class_name(t.target.kind)},
                      {"box", {t.target.x, t.target.y, t.target.w, t.target.h}},
                      {"ranged", t.ranged},
                      {"known_height_m", rounded(t.target.distance_m, 1000)}};
  if (!t.ranged) {
    j["why"] = t.why;
    return j;
  }
  j.update({{"x_m", rounded(t.p_m.x, 10000)}, {"y_m", rounded(t.p_m.y, 10000)}, {"z_m", rounded(t.p_m.z, 10000)},
            {"sigma_z_m", rounded(t.sigma_z_m, 10000)}, {"forward_m", rounded(t.forward_m, 10000)},
            {"left_m", rounded(t.left_m, 10000)}, {"sigma_forward_m", rounded(t.sigma_forward_m, 10000)},
            {"disparity_px", rounded(t.disparity_px, 1000)}});
  return j;
}

void print_table(const StereoArgs& a, std::span<const stereo::RangedTarget> ranged) {
  std::printf("%s | %s: %zu target(s) in the left image\n", a.left.c_str(), a.right.c_str(), ranged.size());
  for (const stereo::RangedTarget& t : ranged) {
    if (t.ranged)
      std::printf("  %d %-8s X %+.3f Y %+.3f Z %.3f m (sigma %.3f m); forward %.3f m, left %+.3f m; disparity %.2f px\n",
                  t.target.number, vision::class_name(t.target.kind), t.p_m.x, t.p_m.y, t.p_m.z, t.sigma_z_m,
                  t.forward_m, t.left_m, t.disparity_px);
    else
      std::printf("  %d %-8s unranged: %s\n", t.target.number, vision::class_name(t.target.kind), t.why);
  }
}

robot::RobotDescription robot_of(const StereoArgs& a, robot::RobotDescription robot, const stereo::StereoCalibration& c) {
  robot.camera.srgb = a.response == "srgb";
  robot.camera.gamma = 1.0;
  robot.camera.stereo = true;
  robot.camera.baseline_m = c.baseline_m();
  return robot;
}

void run(const StereoArgs& a) {
  if (!a.out.empty()) require_writable_target(a.out, "PNG image");
  const robot::RobotDescription robot = a.robot.empty() ? robot::RobotDescription{} : config::load_robot_file(a.robot);
  const cv::Mat left = vision::load_bgr_image(a.left), right = vision::load_bgr_image(a.right);
  if (left.size() != right.size())
    throw InputError(a.right + ": the image is " + size_text(right) + ", the left one (" + a.left + ") is " +
                     size_text(left) + ": a stereo pair is of one size");
  const stereo::StereoCalibration c = stereo::load_stereo_calibration(a.calib);
  if (c.width_px != left.cols || c.height_px != left.rows)
    throw InputError(a.calib + ": the calibration is of " + std::to_string(c.width_px) + "x" +
                     std::to_string(c.height_px) + " images, the pair's are " + size_text(left) +
                     ": calibrate at the cameras' resolution");
  const vision::ColourSet colours = a.colours.empty() ? vision::default_colours() : vision::load_colours_file(a.colours);
  stereo::StereoRanger ranger(c, robot_of(a, robot, c), colours);
  const auto ranged = ranger.process(left, right);
  if (a.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const stereo::RangedTarget& t : ranged) list.push_back(target_json(t));
    std::printf("%s\n", nlohmann::json{{"targets", list}, {"right_targets", ranger.right_targets().size()}}.dump().c_str());
  } else {
    print_table(a, ranged);
  }
  if (!a.out.empty()) {
    cv::Mat pair;
    stereo::draw_stereo(ranger.rig(), left, right, ranged, ranger.right_targets(), pair);
    vision::save_image(pair, a.out);
  }
}

}  // namespace

void add_stereo_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<StereoArgs>();
  CLI::App* cmd = root.add_subcommand(
      "stereo",
      "Range the criminals and hostages of a stereo pair (docs/stereo.md): both images perceived, targets\n"
      "matched along the epipolar lines, disparity refined by block matching, X, Y, Z triangulated.\n"
      "  robocop stereo left.png right.png --calib stereo.yaml            table of targets\n"
      "  robocop stereo left.png right.png --calib stereo.yaml --json     {\"targets\":[...]}\n"
      "  robocop stereo left.png right.png --calib stereo.yaml --out pair.png   rectified pair, epipolar lines, matches");
  cmd->add_option("left", args->left, "Left camera's image (8-bit BGR)")->required();
  cmd->add_option("right", args->right, "Right camera's image, of the same size")->required();
  cmd->add_option("--calib", args->calib, "Stereo calibration file (robocop stereo-calibrate)")->required();
  cmd->add_option("--robot", args->robot, "Robot file (robot.yaml): the cameras' height and tilt, the cylinders' size");
  cmd->add_option("--colours", args->colours, "Colours file (YAML, from robocop calibrate)");
  cmd->add_option("--response", args->response,
                  "How the images' cameras encoded them: srgb (webcams) or linear (the simulator's default camera)")
      ->check(CLI::IsMember({"srgb", "linear"}))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Annotated side-by-side image (rectified, epipolar lines, matches)");
  cmd->add_flag("--json", args->json,
                "Print JSON: {\"targets\":[{number,kind,box,ranged,known_height_m,why | x_m,y_m,z_m,sigma_z_m,"
                "forward_m,left_m,sigma_forward_m,disparity_px}],\"right_targets\":N}");
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_stereo_command);

}  // namespace robocop::cli
