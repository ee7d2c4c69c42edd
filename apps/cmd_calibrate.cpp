// `robocop calibrate`: the tutorial's click calibration — click a pixel, take
// the mean (or modal) B, G, R of its neighbourhood, assign it to a class with a
// key, adjust the tolerance, save a colours file. Headless with --at/--class.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "apps/output_paths.h"
#include "common/errors.h"
#include "vision/calibration.h"
#include "vision/colour_lut.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

struct CalibrateArgs {
  std::string image;
  std::vector<std::string> at;
  std::vector<std::string> cls;
  std::string out = "colours.yaml";
  std::string from;
  std::string model = "chroma";
  std::string stat = "mean";
  int radius = 3;
  std::optional<double> tolerance;
  bool replace = false;
  std::string response = "srgb";  // how the image's camera encoded it
};

Response image_response(const CalibrateArgs& a) { return {a.response == "srgb", 1.0}; }

// A clicked colour in the set's samples' levels (those of the camera they were measured through).
std::array<double, 3> in_set_levels(const vision::ColourSet& set, const Response& image, std::array<double, 3> bgr) {
  const Response to = set.samples_response();
  if (to.srgb == image.srgb && to.gamma == image.gamma) return bgr;
  for (double& c : bgr) c = 255.0 * encode(to, decode(image, c / 255.0));
  return bgr;
}

std::pair<int, int> parse_point(const std::string& s) {
  const auto comma = s.find(',');
  auto bad = [&] { return InputError("calibrate: --at '" + s + "' is not a point (expected X,Y in pixels, e.g. 120,80)"); };
  if (comma == std::string::npos) throw bad();
  try {
    std::size_t a = 0, b = 0;
    const int x = std::stoi(s.substr(0, comma), &a);
    const int y = std::stoi(s.substr(comma + 1), &b);
    if (a != comma || b != s.size() - comma - 1) throw bad();
    return {x, y};
  } catch (const std::logic_error&) {
    throw bad();
  }
}

vision::ColourClass parse_cls(const std::string& name) {
  const auto c = vision::parse_class(name);
  if (!c) throw InputError("calibrate: class '" + name + "' is not known (expected criminal, hostage, line or door)");
  return *c;
}

vision::ColourSet starting_set(const CalibrateArgs& a) {
  const auto no_bands = [](vision::ModelKind m, const std::string& what) {
    if (m == vision::ModelKind::Bands)
      throw InputError("calibrate: " + what + " is the bands model, which takes no clicked samples (its bands are "
                       "built in: robocop detect --model bands); calibrate the chroma or tutorial model");
  };
  if (!a.from.empty()) {
    vision::ColourSet set = vision::load_colours_file(a.from);
    no_bands(set.model, a.from);
    return set;
  }
  const auto model = vision::parse_model(a.model);
  if (!model) throw InputError("calibrate: --model '" + a.model + "' is not known (expected chroma or tutorial)");
  no_bands(*model, "--model bands");
  vision::ColourSet set;
  set.model = *model;
  set.tolerance = vision::default_tolerance(*model);
  set.samples_srgb = image_response(a).srgb;  // clicked samples are in the image's levels
  return set;
}

void print_sample(const char* what, vision::ColourClass c, int x, int y, const std::array<double, 3>& bgr) {
  std::printf("%s %s at (%d,%d): B %.2f G %.2f R %.2f\n", what, vision::class_name(c), x, y, bgr[0], bgr[1], bgr[2]);
  std::fflush(stdout);
}

void run_headless(const CalibrateArgs& a, const cv::Mat& img, vision::SampleStat stat) {
  if (a.at.size() != a.cls.size())
    throw InputError("calibrate: " + std::to_string(a.at.size()) + " --at but " + std::to_string(a.cls.size()) +
                     " --class (expected one --class per --at)");
  vision::ColourSet set = starting_set(a);
  if (a.tolerance) set.tolerance = *a.tolerance;
  // Check every point before writing anything.
  std::vector<std::pair<vision::ColourClass, std::array<double, 3>>> picks;
  for (std::size_t i = 0; i < a.at.size(); ++i) {
    const auto [x, y] = parse_point(a.at[i]);
    const auto c = parse_cls(a.cls[i]);
    const auto bgr = vision::sample_at(img, x, y, a.radius, stat);
    print_sample("sampled", c, x, y, bgr);
    picks.emplace_back(c, bgr);
  }
  std::vector<bool> replaced(vision::kNumClasses, false);
  for (const auto& [c, bgr] : picks) {
    const bool first = !replaced[static_cast<std::size_t>(c)];
    vision::add_sample(set, c, in_set_levels(set, image_response(a), bgr), a.replace && first);
    replaced[static_cast<std::size_t>(c)] = true;
  }
  vision::validate_colours(set, "calibrate");
  vision::save_colours_file(set, a.out);
  std::printf("wrote %s: %zu sample(s), model %s, tolerance %g\n", a.out.c_str(), set.samples.size(),
              vision::model_name(set.model), set.tolerance);
}

// Qt aborts the process (SIGABRT) when it finds no display; say so first.
void require_display() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 && *x11) || (wayland && *wayland)) return;
  throw InputError(
      "calibrate: no display (DISPLAY is not set), and the click window needs one; without a display, sample "
      "headless: robocop calibrate IMAGE --at X,Y --class NAME [--at X,Y --class NAME ...] --out colours.yaml");
}

// The interactive window.
struct Gui {
  cv::Mat image;
  vision::ColourSet set;
  vision::SampleStat stat = vision::SampleStat::Mean;
  int radius = 3;
  std::optional<std::array<double, 3>> last;
  int last_x = -1, last_y = -1;
  bool dirty = true, changed = false;
  Response response;  // the image's camera's
};

void on_mouse(int event, int x, int y, int, void* user) {
  auto* g = static_cast<Gui*>(user);
  if (event != cv::EVENT_LBUTTONDOWN) return;
  if (x < 0 || y < 0 || x >= g->image.cols || y >= g->image.rows) return;
  g->last = vision::sample_at(g->image, x, y, g->radius, g->stat);
  g->last_x = x;
  g->last_y = y;
  std::printf("click at (%d,%d): %s B %.2f G %.2f R %.2f (press c/h/l/d to assign)\n", x, y,
              vision::sample_stat_name(g->stat), (*g->last)[0], (*g->last)[1], (*g->last)[2]);
  std::fflush(stdout);
  g->dirty = true;
}

void redraw(const Gui& g, const char* window) {
  cv::Mat view = g.image.clone();
  // Show what the current colours classify, as a tint over the image.
  if (!g.set.samples.empty()) {
    const vision::ColourLut lut(g.set, g.response);
    cv::Mat cls;
    lut.classify_image(g.image, cls);
    for (int y = 0; y < view.rows; ++y) {
      std::uint8_t* p = view.ptr<std::uint8_t>(y);
      const std::uint8_t* c = cls.ptr<std::uint8_t>(y);
      for (int x = 0; x < view.cols; ++x)
        if (c[x] && ((x + y) & 3) == 0) p[3 * x] = p[3 * x + 1] = p[3 * x + 2] = 255;
    }
  }
  if (g.last) cv::rectangle(view, cv::Rect(g.last_x - g.radius, g.last_y - g.radius, 2 * g.radius + 1, 2 * g.radius + 1),
                            cv::Scalar(255, 255, 0), 1);
  char line[160];
  std::snprintf(line, sizeof line, "%s tol %.3g  %s  samples %zu   c h l d: assign  m: mean/mode  +/-: tol  s: save  q: quit",
                vision::model_name(g.set.model), g.set.tolerance, vision::sample_stat_name(g.stat), g.set.samples.size());
  cv::rectangle(view, cv::Rect(0, view.rows - 18, view.cols, 18), cv::Scalar(0, 0, 0), -1);
  cv::putText(view, line, cv::Point(4, view.rows - 5), cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(255, 255, 255), 1);
  cv::imshow(window, view);
}

void run_gui(const CalibrateArgs& a, const cv::Mat& img, vision::SampleStat stat) {
  Gui g;
  g.image = img;
  g.set = starting_set(a);
  g.response = image_response(a);
  if (a.tolerance) g.set.tolerance = *a.tolerance;
  g.stat = stat;
  g.radius = a.radius;
  const char* window = "robocop calibrate";
  try {
    cv::namedWindow(window, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("calibrate: cannot open a window (" + e.msg + "); use --at X,Y --class NAME without a display");
  }
  cv::setMouseCallback(window, on_mouse, &g);
  std::printf("window open: click a pixel, then press c (criminal), h (hostage), l (line) or d (door)\n");
  std::fflush(stdout);
  const double step = g.set.model == vision::ModelKind::Tutorial ? 1.0 : 0.01;
  const double max_tol = g.set.model == vision::ModelKind::Tutorial ? 255.0 : 1.0;
  for (;;) {
    if (g.dirty) {
      redraw(g, window);
      g.dirty = false;
    }
    const int key = cv::waitKey(30);
    if (key < 0) {
      if (cv::getWindowProperty(window, cv::WND_PROP_VISIBLE) < 1) break;  // closed
      continue;
    }
    const int k = key & 0xFF;
    if (k == 'q' || k == 27) break;
    if (k == 'm') {
      g.stat = g.stat == vision::SampleStat::Mean ? vision::SampleStat::Mode : vision::SampleStat::Mean;
      if (g.last) g.last = vision::sample_at(g.image, g.last_x, g.last_y, g.radius, g.stat);
      std::printf("statistic: %s\n", vision::sample_stat_name(g.stat));
    } else if (k == '+' || k == '=') {
      g.set.tolerance = std::min(max_tol, g.set.tolerance + step);
      std::printf("tolerance: %g\n", g.set.tolerance);
    } else if (k == '-' || k == '_') {
      g.set.tolerance = std::max(0.0, g.set.tolerance - step);
      std::printf("tolerance: %g\n", g.set.tolerance);
    } else if (k == 'c' || k == 'h' || k == 'l' || k == 'd') {
      const auto c = k == 'c' ? vision::ColourClass::Criminal
                   : k == 'h' ? vision::ColourClass::Hostage
                   : k == 'l' ? vision::ColourClass::Line
                              : vision::ColourClass::Door;
      if (!g.last) {
        std::printf("no sample yet: click a pixel first\n");
      } else {
        vision::add_sample(g.set, c, in_set_levels(g.set, image_response(a), *g.last), a.replace);
        print_sample("assigned", c, g.last_x, g.last_y, *g.last);
        g.changed = true;
      }
    } else if (k == 's') {
      if (g.set.samples.empty()) {
        std::printf("nothing to save: no samples yet\n");
      } else {
        try {
          vision::save_colours_file(g.set, a.out);
          std::printf("wrote %s: %zu sample(s)\n", a.out.c_str(), g.set.samples.size());
          g.changed = false;
        } catch (const std::runtime_error& e) {  // keep the session: the samples are still here
          std::printf("not saved: %s\n", e.what());
        }
      }
    }
    std::fflush(stdout);
    g.dirty = true;
  }
  cv::destroyAllWindows();
  if (g.changed) std::printf("quit with unsaved samples (press s to save before q)\n");
}

}  // namespace

void add_calibrate_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "calibrate",
      "Colour calibration as in the tutorial: click on a target in a still image; the mean (or modal)\n"
      "B, G, R of the pixels around the click becomes that class's colour; save a colours file.\n"
      "Window keys: c criminal, h hostage, l line, d door (assign the last click), m mean/mode,\n"
      "+/- tolerance, s save, q or Esc quit. Pixels the current colours classify are dotted white.\n"
      "  robocop calibrate frame.png --out colours.yaml                       (window)\n"
      "  robocop calibrate frame.png --at 120,80 --class criminal --at 300,90 --class hostage\n"
      "  robocop calibrate frame.png --model tutorial --tolerance 10 --at 120,80 --class criminal");
  cmd->add_option("image", args->image, "Still image (8-bit BGR)")->required();
  cmd->add_option("--at", args->at, "Headless: sample at X,Y (repeatable, pairs with --class)");
  cmd->add_option("--class", args->cls, "Headless: class of the matching --at: criminal, hostage, line, door");
  cmd->add_option("--out", args->out, "Colours file to write")->capture_default_str();
  cmd->add_option("--from", args->from, "Start from this colours file (its model, tolerances, samples)");
  cmd->add_option("--model", args->model, "Without --from: chroma or tutorial (BGR +-tolerance box)")->capture_default_str();
  cmd->add_option("--stat", args->stat, "Neighbourhood statistic: mean or mode (per channel)")->capture_default_str();
  cmd->add_option("--radius", args->radius, "Neighbourhood half-size [px], 0..50 (3 = 7x7)")->capture_default_str();
  cmd->add_option("--tolerance", args->tolerance, "Tolerance (chroma: 0..1 chromaticity; tutorial: 0..255 levels)");
  cmd->add_option("--response", args->response,
                  "How the image's camera encoded it: srgb (webcams, photos) or "
                  "linear (the simulator's default camera and frames it wrote: camera.srgb false); the samples are stored with it")
      ->check(CLI::IsMember({"srgb", "linear"}))
      ->capture_default_str();
  cmd->add_flag("--replace", args->replace, "A new sample replaces the class's earlier samples instead of adding");
  cmd->callback([args, &exit_code] {
    if (args->stat != "mean" && args->stat != "mode")
      throw InputError("calibrate: --stat '" + args->stat + "' is not known (expected mean or mode)");
    const auto stat = args->stat == "mean" ? vision::SampleStat::Mean : vision::SampleStat::Mode;
    if (args->radius < 0 || args->radius > 50)
      throw InputError("calibrate: --radius " + std::to_string(args->radius) + " is out of range (expected 0..50)");
    const cv::Mat img = vision::load_bgr_image(args->image);
    require_writable_target(args->out, "colours file");
    if (!args->at.empty() || !args->cls.empty()) {
      run_headless(*args, img, stat);
    } else {
      require_display();
      run_gui(*args, img, stat);
    }
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_calibrate_command);

}  // namespace robocop::cli
