// `robocop calibrate`: the tutorial's click calibration, and more — click a
// pixel (the mean or modal B, G, R of its neighbourhood) or drag a rectangle
// over a target (its colour and its spread, which sets that sample's
// tolerance), on one image or several taken under different lights, assign
// each to a class, save a colours file; after each change, how well the
// classes separate. Headless with --at/--class.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/calibrate_support.h"
#include "apps/calibrate_window.h"
#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "vision/calibration.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

vision::ColourClass parse_cls(const std::string& name) {
  const auto c = vision::parse_class(name);
  if (!c) throw InputError("calibrate: class '" + name + "' is not known (expected criminal, hostage, line or door)");
  return *c;
}

void run_headless(const CalibrateArgs& a, const std::vector<cv::Mat>& images, vision::SampleStat stat) {
  if (a.at.size() != a.cls.size())
    throw InputError("calibrate: " + std::to_string(a.at.size()) + " --at but " + std::to_string(a.cls.size()) +
                     " --class (expected one --class per --at)");
  vision::ColourSet set = starting_set(a);
  if (a.tolerance) set.tolerance = *a.tolerance;
  // Check every point and region before writing anything.
  std::vector<Pick> picks;
  for (std::size_t i = 0; i < a.at.size(); ++i) {
    const Where w = parse_where(a.at[i], images.size());
    picks.push_back(take_pick(a, images, set, parse_cls(a.cls[i]), w, stat));
    print_pick("sampled", picks.back());
  }
  std::vector<bool> replaced(vision::kNumClasses, false);
  for (const Pick& p : picks) {
    const bool first = !replaced[static_cast<std::size_t>(p.cls)];
    add_pick(set, p, image_response(a), a.replace && first);
    replaced[static_cast<std::size_t>(p.cls)] = true;
  }
  vision::validate_colours(set, "calibrate");
  print_report(set, image_response(a), images, picks);
  vision::save_colours_file(set, a.out);
  std::printf("wrote %s: %zu sample(s), model %s, tolerance %g\n", a.out.c_str(), set.samples.size(),
              vision::model_name(set.model), set.tolerance);
}

void add_options(CLI::App* cmd, CalibrateArgs& a) {
  cmd->add_option("images", a.images, "Still images (8-bit BGR), e.g. frames under different lights")->required();
  cmd->add_option("--at", a.at,
                  "Headless: sample at X,Y (a click) or X,Y,W,H (a region), on image N with N: in front "
                  "(default 1); repeatable, pairs with --class");
  cmd->add_option("--class", a.cls, "Headless: class of the matching --at: criminal, hostage, line, door");
  cmd->add_option("--out", a.out, "Colours file to write")->capture_default_str();
  cmd->add_option("--from", a.from, "Start from this colours file (its model, tolerances, samples)");
  cmd->add_option("--model", a.model, "Without --from: chroma or tutorial (BGR +-tolerance box)")->capture_default_str();
  cmd->add_option("--stat", a.stat, "Statistic of a click's neighbourhood or a region: mean or mode (per channel)")
      ->capture_default_str();
  cmd->add_option("--radius", a.radius, "A click's neighbourhood half-size [px], 0..50 (3 = 7x7)")->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance, "Tolerance (chroma: 0..1 chromaticity; tutorial: 0..255 levels)");
  cmd->add_option("--response", a.response,
                  "How the images' camera encoded them: srgb (webcams, photos) or "
                  "linear (the simulator's default camera and frames it wrote: camera.srgb false); the samples are stored with it")
      ->check(CLI::IsMember({"srgb", "linear"}))
      ->capture_default_str();
  cmd->add_flag("--replace", a.replace, "A new sample replaces the class's earlier samples instead of adding");
}

}  // namespace

void add_calibrate_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "calibrate",
      "Colour calibration as in the tutorial, and more: click on a target (the mean or modal B, G, R\n"
      "around the click) or drag a rectangle over it (its colour, and a tolerance that takes in 95 % of\n"
      "its pixels), on one image or several under different lights; assign each to a class; save a\n"
      "colours file. After each change it prints how far apart the classes are and what the colours\n"
      "make of each sample's pixels.\n"
      "Window keys: c criminal, h hostage, l line, d door (assign the last click or rectangle),\n"
      "n next image, m mean/mode, +/- tolerance, s save, q or Esc quit. Classified pixels are dotted white.\n"
      "  robocop calibrate frame.png --out colours.yaml                       (window)\n"
      "  robocop calibrate frame.png --at 120,80 --class criminal --at 300,90 --class hostage\n"
      "  robocop calibrate lit.png dark.png --at 100,60,30,80 --class criminal --at 2:110,70,20,60 --class criminal\n"
      "  robocop calibrate frame.png --model tutorial --tolerance 10 --at 120,80 --class criminal");
  add_options(cmd, *args);
  cmd->callback([args, &exit_code] {
    if (args->stat != "mean" && args->stat != "mode")
      throw InputError("calibrate: --stat '" + args->stat + "' is not known (expected mean or mode)");
    const auto stat = args->stat == "mean" ? vision::SampleStat::Mean : vision::SampleStat::Mode;
    if (args->radius < 0 || args->radius > 50)
      throw InputError("calibrate: --radius " + std::to_string(args->radius) + " is out of range (expected 0..50)");
    std::vector<cv::Mat> images;
    for (const auto& path : args->images) images.push_back(vision::load_bgr_image(path));
    require_writable_target(args->out, "colours file");
    if (!args->at.empty() || !args->cls.empty()) {
      run_headless(*args, images, stat);
    } else {
      require_display();
      run_window(*args, images, stat);
    }
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_calibrate_command);

}  // namespace robocop::cli
