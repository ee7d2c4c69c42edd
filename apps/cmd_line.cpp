// `robocop line`: the tutorial's line-following analysis of one image — the
// 20 rows in 4 groups, each group's centre of area, the decision and error —
// as text, JSON or an annotated image.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "common/errors.h"
#include "control/line_tutorial.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"
#include "vision/perception.h"

namespace robocop::cli {

namespace {

struct LineArgs {
  std::string image;
  std::string out;
  std::string colours;
  std::string model = "chroma";
  bool json = false;
  int threshold = -1;
  control::TutorialLineParams params;
};

double round2(double v) { return std::round(v * 100.0) / 100.0; }
double round4(double v) { return std::round(v * 10000.0) / 10000.0; }

// The binary line image: vision's Line class, or grey > threshold (the tutorial's way).
cv::Mat line_mask(const cv::Mat& img, const LineArgs& a) {
  cv::Mat mask;
  if (a.threshold >= 0) {
    cv::Mat grey;
    if (img.channels() == 3) cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
    else grey = img;
    cv::threshold(grey, mask, a.threshold, 255, cv::THRESH_BINARY);
    return mask;
  }
  if (img.channels() != 3)
    throw InputError("line: " + a.image + " is a 1-channel (grey) image; colour classes need 3 channels "
                     "(BGR) — give --threshold T to threshold it instead");
  const auto model = vision::parse_model(a.model);
  if (!model) throw InputError("line: --model '" + a.model + "' is not known (expected chroma or tutorial)");
  const vision::ColourSet colours = a.colours.empty() ? vision::default_colours(*model) : vision::load_colours_file(a.colours);
  vision::CameraModel cam;  // only the size matters for the class image
  cam.width_px = img.cols;
  cam.height_px = img.rows;
  // On the heap: the colour lookup table is large for a stack frame.
  const auto perception = std::make_unique<vision::Perception>(colours, cam);
  perception->process(img);
  perception->mask(vision::ColourClass::Line, mask);
  return mask;
}

void draw(const cv::Mat& img, const cv::Mat& mask, const control::TutorialLineResult& r, const std::string& path) {
  cv::Mat shot;
  if (img.channels() == 3) shot = img.clone();
  else cv::cvtColor(img, shot, cv::COLOR_GRAY2BGR);
  // Line pixels tinted so the mask can be judged against the picture.
  for (int y = 0; y < shot.rows; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    cv::Vec3b* d = shot.ptr<cv::Vec3b>(y);
    for (int x = 0; x < shot.cols; ++x)
      if (m[x]) d[x] = cv::Vec3b(static_cast<std::uint8_t>(d[x][0] / 2), static_cast<std::uint8_t>(d[x][1] / 2 + 127), static_cast<std::uint8_t>(d[x][2] / 2 + 127));
  }
  const cv::Scalar group_colour[control::kTutorialGroups] = {{0, 0, 255}, {0, 165, 255}, {0, 255, 255}, {255, 255, 0}};
  for (int i = 0; i < control::kTutorialPortions; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const cv::Scalar c = group_colour[i / control::kTutorialPortionsPerGroup];
    cv::line(shot, {0, r.rows[k]}, {shot.cols - 1, r.rows[k]}, c * 0.35, 1);
    if (r.run_x0[k] >= 0) cv::line(shot, {r.run_x0[k], r.rows[k]}, {r.run_x1[k] - 1, r.rows[k]}, c, 1);
  }
  cv::line(shot, {shot.cols / 2, r.rows[control::kTutorialPortions - 1]}, {shot.cols / 2, shot.rows - 1}, {255, 255, 255}, 1);
  for (std::size_t g = 0; g < control::kTutorialGroups; ++g) {
    if (!r.centres[g]) continue;
    const int y = (r.rows[g * 5] + r.rows[g * 5 + 4]) / 2;
    cv::circle(shot, {static_cast<int>(std::lround(*r.centres[g])), y}, 4, group_colour[g], cv::FILLED);
  }
  const std::string text = std::string(control::to_string(r.decision)) + " (" + control::to_string(r.rule) + ")";
  cv::putText(shot, text, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 3);
  cv::putText(shot, text, {6, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1);
  vision::save_image(shot, path);
}

void run(const LineArgs& a) {
  if (a.threshold > 255) throw InputError("line: --threshold must be 0..255, got " + std::to_string(a.threshold));
  if (!(a.params.band_top >= 0.0 && a.params.band_top < 1.0))
    throw InputError("line: --band-top must be in [0, 1)");
  if (a.params.min_run_px < 1) throw InputError("line: --min-run must be at least 1 px");
  if (!(a.params.threshold1 >= 0.0) || !(a.params.threshold2 >= 0.0))
    throw InputError("line: --threshold1 and --threshold2 must be non-negative");
  const cv::Mat img = vision::load_grey_or_bgr_image(a.image);
  if (img.rows - static_cast<int>(std::floor(a.params.band_top * img.rows)) < control::kTutorialPortions)
    throw InputError("line: " + a.image + " is " + std::to_string(img.rows) +
                     " rows high; the band below --band-top must hold at least 20 rows");
  const cv::Mat mask = line_mask(img, a);
  const control::TutorialLineResult r = control::analyse_tutorial_line(mask, a.params);
  if (a.json) {
    nlohmann::json groups = nlohmann::json::array();
    for (std::size_t g = 0; g < control::kTutorialGroups; ++g) {
      nlohmann::json rows = nlohmann::json::array();
      for (std::size_t k = g * 5; k < g * 5 + 5; ++k) rows.push_back(r.rows[k]);
      groups.push_back({{"group", g}, {"rows", rows}, {"portions", r.portions[g]},
                        {"centre_x", r.centres[g] ? nlohmann::json(round2(*r.centres[g])) : nlohmann::json(nullptr)}});
    }
    const nlohmann::json j = {{"image", a.image},
                              {"width", img.cols},
                              {"height", img.rows},
                              {"mask", a.threshold >= 0 ? "threshold " + std::to_string(a.threshold) : std::string("line class")},
                              {"groups", groups},
                              {"decision", control::to_string(r.decision)},
                              {"rule", control::to_string(r.rule)},
                              {"error", round4(r.error)},
                              {"second_error", round4(r.second_error)}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("%s: %s (%s), error %+.3f, second-group error %+.3f\n", a.image.c_str(), control::to_string(r.decision),
                control::to_string(r.rule), r.error, r.second_error);
    for (std::size_t g = 0; g < control::kTutorialGroups; ++g) {
      std::printf("  group %zu rows %d..%d: ", g, r.rows[g * 5], r.rows[g * 5 + 4]);
      if (r.centres[g]) std::printf("centre x %.1f (%d/5 rows)\n", *r.centres[g], r.portions[g]);
      else std::printf("no road (%d/5 rows)\n", r.portions[g]);
    }
  }
  if (!a.out.empty()) draw(img, mask, r, a.out);
}

}  // namespace

void add_line_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<LineArgs>();
  CLI::App* cmd = root.add_subcommand(
      "line",
      "The tutorial's line follower on one image: 20 rows in 4 groups of 5 from the lower part,\n"
      "each group's centre of area, and the decision (forward, left, right, reverse).\n"
      "  robocop line frame.png                      groups, decision and error\n"
      "  robocop line frame.png --json               one JSON object\n"
      "  robocop line frame.png --out shot.png       draw the rows, group centres and the decision\n"
      "  robocop line photo.png --threshold 200      grey threshold instead of the colour classes\n"
      "Without --threshold the line is vision's 'line' colour class (--colours / --model).");
  cmd->add_option("image", args->image, "Image (8-bit BGR, or grey with --threshold)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_option("--out", args->out, "Annotated image");
  cmd->add_option("--threshold", args->threshold, "Grey level above which a pixel is line (0..255)")
      ->check(CLI::Range(0, 255));
  cmd->add_option("--colours", args->colours, "Colours file (YAML) for the line class");
  cmd->add_option("--model", args->model, "Without --colours: chroma or tutorial")->capture_default_str();
  cmd->add_option("--band-top", args->params.band_top, "The 20 rows lie below this fraction of the height")
      ->capture_default_str();
  cmd->add_option("--min-run", args->params.min_run_px, "Shortest run of white pixels that is road [px]")
      ->capture_default_str();
  cmd->add_option("--threshold1", args->params.threshold1, "Bottom group deviation that turns [fraction of half-width]")
      ->capture_default_str();
  cmd->add_option("--threshold2", args->params.threshold2, "Second vs bottom deviation that turns [fraction of half-width]")
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    run(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_line_command);

}  // namespace robocop::cli
