// `robocop detect`: criminals and hostages in still images, as a table, JSON
// or an annotated image. With --camera-calib the camera model has the
// calibration's intrinsics and every image is undistorted before it is
// measured (the annotated image is then the undistorted one); an image of
// another size than the calibration's is bad input.
#include <cmath>
#include <numbers>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/detect_stereo.h"
#include "common/errors.h"
#include "vision/camera_calibration.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"
#include "vision/overlay.h"
#include "vision/perception.h"

namespace robocop::cli {

namespace {

struct DetectArgs {
  std::vector<std::string> images;
  std::string colours;
  std::string model = "chroma";
  std::string shape = "cylinder";
  std::string style = "rectangle";
  std::string out;
  std::string classes_out;
  bool json = false;
  bool open = false;
  int min_area = -1;
  double hfov_deg = 60.0, height_m = 0.15, tilt_deg = 15.0;
  std::string camera_calib;
  DetectStereoArgs stereo;
  std::string response = "srgb";  // how the images' camera encoded them
};

// The camera model of one image: its size, the flags' mount and field of
// view, and the calibration file's intrinsics and distortion if given.
robot::RobotDescription robot_for(const DetectArgs& a, const cv::Mat& img) {
  robot::RobotDescription robot;
  robot.camera.width_px = img.cols;
  robot.camera.height_px = img.rows;
  robot.camera.hfov_deg = a.hfov_deg;
  robot.camera.height_m = a.height_m;
  robot.camera.tilt_deg = a.tilt_deg;
  robot.camera.srgb = a.response == "srgb";
  robot.camera.gamma = 1.0;
  return robot;
}

vision::CameraModel camera_for(const DetectArgs& a, const cv::Mat& img, const std::string& name) {
  const robot::RobotDescription robot = robot_for(a, img);
  if (a.camera_calib.empty()) return vision::camera_model_of(robot);
  try {
    return vision::camera_model_from(robot, a.camera_calib);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

// The JSON schema of one target, written once: each key and how its value
// comes from the Target. The --json help lists these keys.
struct TargetField {
  const char* key;
  nlohmann::json (*value)(const vision::Target&);
};
double rounded(double v, double scale) { return std::round(v * scale) / scale; }
constexpr TargetField kTargetFields[] = {
    {"kind", [](const vision::Target& t) -> nlohmann::json { return vision::class_name(t.kind); }},
    {"number", [](const vision::Target& t) -> nlohmann::json { return t.number; }},
    {"cx", [](const vision::Target& t) -> nlohmann::json { return rounded(t.cx, 100); }},
    {"cy", [](const vision::Target& t) -> nlohmann::json { return rounded(t.cy, 100); }},
    {"x", [](const vision::Target& t) -> nlohmann::json { return t.x; }},
    {"y", [](const vision::Target& t) -> nlohmann::json { return t.y; }},
    {"w", [](const vision::Target& t) -> nlohmann::json { return t.w; }},
    {"h", [](const vision::Target& t) -> nlohmann::json { return t.h; }},
    {"area", [](const vision::Target& t) -> nlohmann::json { return t.area; }},
    {"confidence", [](const vision::Target& t) -> nlohmann::json { return rounded(t.confidence, 1000); }},
    {"distance_m", [](const vision::Target& t) -> nlohmann::json { return rounded(t.distance_m, 1000); }},
    // What distance_m was measured from: height, floor, width, bound, top (the foot hidden), none.
    {"distance_source",
     [](const vision::Target& t) -> nlohmann::json { return vision::distance_source_name(t.distance_source); }},
    {"bearing_deg",
     [](const vision::Target& t) -> nlohmann::json { return rounded(t.bearing_rad * 180.0 / std::numbers::pi, 10); }},
};

nlohmann::json target_json(const vision::Target& t) {
  nlohmann::json j = nlohmann::json::object();
  for (const TargetField& f : kTargetFields) j[f.key] = f.value(t);
  return j;
}

// "{"targets":[{kind,number,…}]}" for the --json help.
std::string target_schema() {
  std::string keys;
  for (const TargetField& f : kTargetFields) keys += (keys.empty() ? "" : ",") + std::string(f.key);
  return "{\"targets\":[{" + keys + "}]}";
}

std::string indexed(const std::string& path, std::size_t i, std::size_t n) {
  if (n == 1) return path;
  const auto dot = path.rfind('.');
  const std::string stem = dot == std::string::npos ? path : path.substr(0, dot);
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  return stem + "_" + std::to_string(i + 1) + ext;
}

vision::PerceptionOptions perception_options(const DetectArgs& a, const cv::Mat& img) {
  vision::PerceptionOptions po;
  po.segment.open3x3 = a.open;
  po.targets.filter = a.shape == "any" ? vision::ShapeFilter::Any : vision::ShapeFilter::Cylinder;
  const double scale = static_cast<double>(img.cols) * img.rows / (640.0 * 480.0);
  po.targets.min_area = a.min_area >= 0 ? a.min_area : std::max(1, static_cast<int>(std::lround(60.0 * scale)));
  po.segment.min_area = std::max(1, std::min(po.targets.min_area, 8));
  return po;
}

void run(const DetectArgs& a) {
  if (a.shape != "cylinder" && a.shape != "any")
    throw InputError("detect: --shape '" + a.shape + "' is not known (expected cylinder or any)");
  if (a.style != "rectangle" && a.style != "circle")
    throw InputError("detect: --style '" + a.style + "' is not known (expected rectangle or circle)");
  const auto model = vision::parse_model(a.model);
  if (!model) throw InputError("detect: --model '" + a.model + "' is not known (expected chroma, bands or tutorial)");
  if (!(a.hfov_deg > 1.0 && a.hfov_deg < 179.0)) throw InputError("detect: --hfov must be in (1, 179) degrees");
  if (!(a.height_m > 0.0 && a.height_m < 10.0)) throw InputError("detect: --camera-height must be in (0, 10) m");
  if (!(a.tilt_deg > -89.0 && a.tilt_deg < 89.0)) throw InputError("detect: --tilt must be in (-89, 89) degrees");
  const vision::ColourSet colours = a.colours.empty() ? vision::default_colours(*model) : vision::load_colours_file(a.colours);
  // Load and check every image first: bad input fails before any output.
  std::vector<cv::Mat> frames;
  for (const auto& path : a.images) frames.push_back(vision::load_bgr_image(path));
  std::vector<vision::CameraModel> cameras;
  for (std::size_t i = 0; i < frames.size(); ++i) cameras.push_back(camera_for(a, frames[i], a.images[i]));
  std::optional<DetectStereo> pair;
  if (a.stereo.right.empty() && !a.stereo.stereo_calib.empty())
    throw InputError("--stereo-calib: given without --camera-right (the right camera's image)");
  if (!a.stereo.right.empty()) {
    if (frames.size() != 1 || !a.camera_calib.empty())
      throw InputError("--camera-right: expected one (left) image and no --camera-calib (--stereo-calib holds both cameras)");
    pair.emplace(a.stereo, robot_for(a, frames[0]), frames[0], a.images[0], colours, perception_options(a, frames[0]));
  }
  nlohmann::json all = nlohmann::json::array();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const cv::Mat& img = frames[i];
    const vision::CameraModel& cam = cameras[i];
    vision::Perception perception(colours, cam, perception_options(a, img));
    const auto targets = perception.process(img);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& t : targets) list.push_back(target_json(t));
    const nlohmann::json ranged = pair ? pair->run() : nlohmann::json();
    if (a.json) {
      all.push_back({{"image", a.images[i]}, {"targets", list}});
      if (pair) all.back()["stereo"] = ranged;
    } else {
      std::printf("%s: %zu target(s)\n", a.images[i].c_str(), targets.size());
      for (const auto& t : targets)
        std::printf("  %d %-8s centre (%.1f, %.1f) box %d,%d %dx%d area %d confidence %.2f distance %.2f m (from %s) "
                    "bearing %.1f deg\n",
                    t.number, vision::class_name(t.kind), t.cx, t.cy, t.x, t.y, t.w, t.h, t.area, t.confidence,
                    t.distance_m, vision::distance_source_name(t.distance_source), t.bearing_rad * 180.0 / std::numbers::pi);
      if (pair) pair->print(ranged);
    }
    if (!a.out.empty()) {
      cv::Mat shot = perception.undistorted() ? perception.undistorted()->clone() : img.clone();
      vision::draw_targets(shot, targets, a.style == "circle" ? vision::OverlayStyle::Circle : vision::OverlayStyle::Rectangle);
      vision::save_image(shot, indexed(a.out, i, frames.size()));
    }
    if (!a.classes_out.empty()) {
      // Each class painted in its colour: criminal red, hostage green, line white, door blue.
      const cv::Mat& cls = perception.classes();
      cv::Mat vis(cls.rows, cls.cols, CV_8UC3, cv::Scalar(0, 0, 0));
      for (int y = 0; y < cls.rows; ++y) {
        const std::uint8_t* s = cls.ptr<std::uint8_t>(y);
        std::uint8_t* d = vis.ptr<std::uint8_t>(y);
        for (int x = 0; x < cls.cols; ++x) {
          static const std::uint8_t paint[9][3] = {{0, 0, 0}, {0, 0, 255}, {0, 255, 0}, {0, 0, 0}, {255, 255, 255},
                                                   {0, 0, 0}, {0, 0, 0},   {0, 0, 0},   {255, 0, 0}};
          const int k = s[x] <= 8 ? s[x] : 0;
          for (int c = 0; c < 3; ++c) d[3 * x + c] = paint[k][c];
        }
      }
      vision::save_image(vis, indexed(a.classes_out, i, frames.size()));
    }
  }
  if (a.json) {
    if (all.size() == 1 && pair)
      std::printf("%s\n", nlohmann::json{{"targets", all[0]["targets"]}, {"stereo", all[0]["stereo"]}}.dump().c_str());
    else if (all.size() == 1) std::printf("%s\n", nlohmann::json{{"targets", all[0]["targets"]}}.dump().c_str());
    else for (const auto& j : all) std::printf("%s\n", nlohmann::json{{"image", j["image"]}, {"targets", j["targets"]}}.dump().c_str());
  }
}

}  // namespace

void add_detect_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = root.add_subcommand(
      "detect",
      "Find criminals (red) and hostages (green) in images: colour classes through a lookup table,\n"
      "8-connected blobs, rectangle and upright-cylinder tests, distance from the 25 cm height.\n"
      "  robocop detect frame.png                          table of targets\n"
      "  robocop detect a.png b.png --json                 one {\"targets\":[...]} line per image\n"
      "  robocop detect frame.png --out annotated.png      draw rectangles and labels\n"
      "  robocop detect photo.jpg --shape any --colours c.yaml   plain colour blobs, calibrated colours\n"
      "Without --colours, defaults tuned on the simulated arena are used (--model chroma|tutorial).\n"
      "The camera model (for distances and the cylinder test) defaults to the simulated robot's.");
  cmd->add_option("images", args->images, "Images (8-bit BGR: PNG, JPEG, ...)")->required();
  cmd->add_option("--colours", args->colours, "Colours file (YAML, from robocop calibrate)");
  cmd->add_option("--model", args->model, "Without --colours: chroma (darkness-robust), bands (wide paint bands) or tutorial (BGR +-10)")
      ->capture_default_str();
  cmd->add_option("--response", args->response,
                  "How the images' camera encoded them: srgb (webcams, photos) or "
                  "linear (the simulator's default camera and frames it wrote: camera.srgb false); undone before colours are judged")
      ->check(CLI::IsMember({"srgb", "linear"}))
      ->capture_default_str();
  cmd->add_option("--shape", args->shape, "cylinder: only upright cylinders; any: every colour blob")->capture_default_str();
  cmd->add_option("--style", args->style, "Overlay: rectangle or circle")->capture_default_str();
  cmd->add_option("--out", args->out, "Annotated image (with several images: name_1.png, name_2.png, ...)");
  cmd->add_option("--classes-out", args->classes_out, "Image of the per-pixel colour classes");
  cmd->add_flag("--json", args->json, "Print JSON: " + target_schema());
  cmd->add_flag("--open", args->open, "3x3 opening of the class image before labelling (noise removal)");
  cmd->add_option("--min-area", args->min_area, "Smallest target [px] (default 60 at 640x480, scaled with the image)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--hfov", args->hfov_deg, "Camera horizontal field of view [deg], 1..179")
      ->check(CLI::Range(1.0, 179.0))
      ->capture_default_str();
  cmd->add_option("--camera-height", args->height_m, "Camera height above the floor [m], up to 2")
      ->check(CLI::Range(0.001, 2.0))
      ->capture_default_str();
  cmd->add_option("--tilt", args->tilt_deg, "Camera pitch below horizontal [deg], -89..89")
      ->check(CLI::Range(-89.0, 89.0))
      ->capture_default_str();
  cmd->add_option("--camera-calib", args->camera_calib,
                  "Calibration file (robocop camera-calibrate): intrinsics and lens distortion; images are undistorted");
  cmd->add_option("--camera-right", args->stereo.right,
                  "The right camera's image of a stereo pair (the one image given is the left): each target also "
                  "ranged by stereo and fused with its known-height distance");
  cmd->add_option("--stereo-calib", args->stereo.stereo_calib,
                  "With --camera-right: the rig's calibration (robocop stereo-calibrate); without it a parallel pair "
                  "of the flags' camera, --baseline apart");
  cmd->add_option("--baseline", args->stereo.baseline_m, "With --camera-right and no --stereo-calib: the eyes' distance [m]")
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_detect_command);

}  // namespace robocop::cli
