#include "apps/calibrate_window.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "vision/colour_lut.h"
#include "vision/colours_file.h"

namespace robocop::cli {

namespace {

constexpr int kMinDragPx = 3;  // [px] a press and release closer than this in x and y is a click

struct Gui {
  const CalibrateArgs* args = nullptr;
  const std::vector<cv::Mat>* images = nullptr;
  std::size_t image = 0;
  vision::ColourSet set;
  vision::SampleStat stat = vision::SampleStat::Mean;
  std::optional<Pick> last;
  std::vector<Pick> picks;
  cv::Point press{-1, -1}, now{-1, -1};
  bool dragging = false, dirty = true, changed = false;
  const cv::Mat& img() const { return (*images)[image]; }
};

void pick_at(Gui& g, const Where& w) {
  g.last = take_pick(*g.args, *g.images, g.set, vision::ColourClass::Criminal, w, g.stat);
  std::printf("%s at (%d,%d) %dx%d: %s B %.2f G %.2f R %.2f (press c/h/l/d to assign)\n", w.region ? "region" : "click",
              g.last->rect.x, g.last->rect.y, g.last->rect.width, g.last->rect.height, vision::sample_stat_name(g.stat),
              g.last->bgr[0], g.last->bgr[1], g.last->bgr[2]);
  std::fflush(stdout);
}

void on_mouse(int event, int x, int y, int, void* user) {
  auto* g = static_cast<Gui*>(user);
  const cv::Mat& img = g->img();
  x = std::clamp(x, 0, img.cols - 1);
  y = std::clamp(y, 0, img.rows - 1);
  if (event == cv::EVENT_LBUTTONDOWN) {
    g->press = g->now = {x, y};
    g->dragging = true;
  } else if (event == cv::EVENT_MOUSEMOVE && g->dragging) {
    g->now = {x, y};
    g->dirty = true;
  } else if (event == cv::EVENT_LBUTTONUP && g->dragging) {
    g->dragging = false;
    Where w;
    w.image = g->image;
    if (std::abs(x - g->press.x) >= kMinDragPx && std::abs(y - g->press.y) >= kMinDragPx) {
      w.region = true;
      w.x = std::min(x, g->press.x);
      w.y = std::min(y, g->press.y);
      w.w = std::abs(x - g->press.x) + 1;
      w.h = std::abs(y - g->press.y) + 1;
    } else {
      w.x = g->press.x;
      w.y = g->press.y;
    }
    pick_at(*g, w);
    g->dirty = true;
  }
}

void redraw(const Gui& g, const char* window) {
  cv::Mat view = g.img().clone();
  if (!g.set.samples.empty()) {  // what the current colours classify, dotted white
    const vision::ColourLut lut(g.set, image_response(*g.args));
    cv::Mat cls;
    lut.classify_image(g.img(), cls);
    for (int y = 0; y < view.rows; ++y) {
      std::uint8_t* p = view.ptr<std::uint8_t>(y);
      const std::uint8_t* c = cls.ptr<std::uint8_t>(y);
      for (int x = 0; x < view.cols; ++x)
        if (c[x] && ((x + y) & 3) == 0) p[3 * x] = p[3 * x + 1] = p[3 * x + 2] = 255;
    }
  }
  if (g.dragging) cv::rectangle(view, cv::Rect(g.press, g.now), cv::Scalar(0, 255, 255), 1);
  if (g.last && g.last->image == g.image) cv::rectangle(view, g.last->rect, cv::Scalar(255, 255, 0), 1);
  char line[200];
  std::snprintf(line, sizeof line,
                "image %zu/%zu  %s tol %.3g  %s  samples %zu   c h l d: assign  n: next image  m: mean/mode  +/-: tol  "
                "s: save  q: quit",
                g.image + 1, g.images->size(), vision::model_name(g.set.model), g.set.tolerance,
                vision::sample_stat_name(g.stat), g.set.samples.size());
  cv::rectangle(view, cv::Rect(0, view.rows - 18, view.cols, 18), cv::Scalar(0, 0, 0), -1);
  cv::putText(view, line, cv::Point(4, view.rows - 5), cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(255, 255, 255), 1);
  cv::imshow(window, view);
}

void save(Gui& g) {
  if (g.set.samples.empty()) {
    std::printf("nothing to save: no samples yet\n");
    return;
  }
  try {
    vision::save_colours_file(g.set, g.args->out);
    std::printf("wrote %s: %zu sample(s)\n", g.args->out.c_str(), g.set.samples.size());
    g.changed = false;
  } catch (const std::runtime_error& e) {  // keep the session: the samples are still here
    std::printf("not saved: %s\n", e.what());
  }
}

void assign(Gui& g, vision::ColourClass c) {
  if (!g.last) {
    std::printf("no sample yet: click a pixel or drag a rectangle first\n");
    return;
  }
  g.last->cls = c;
  add_pick(g.set, *g.last, image_response(*g.args), g.args->replace);
  g.picks.push_back(*g.last);
  print_pick("assigned", *g.last);
  print_report(g.set, image_response(*g.args), *g.images, g.picks);
  g.changed = true;
}

// Handles one key; false to quit.
bool on_key(Gui& g, int k) {
  const double step = g.set.model == vision::ModelKind::Tutorial ? 1.0 : 0.01;
  const double max_tol = g.set.model == vision::ModelKind::Tutorial ? 255.0 : 1.0;
  if (k == 'q' || k == 27) return false;
  if (k == 'm') {
    g.stat = g.stat == vision::SampleStat::Mean ? vision::SampleStat::Mode : vision::SampleStat::Mean;
    std::printf("statistic: %s (for the next sample)\n", vision::sample_stat_name(g.stat));
  } else if (k == 'n') {
    g.image = (g.image + 1) % g.images->size();
    std::printf("image %zu of %zu: %s\n", g.image + 1, g.images->size(), g.args->images[g.image].c_str());
  } else if (k == '+' || k == '=' || k == '-' || k == '_') {
    const bool up = k == '+' || k == '=';
    g.set.tolerance = std::clamp(g.set.tolerance + (up ? step : -step), 0.0, max_tol);
    std::printf("tolerance: %g\n", g.set.tolerance);
  } else if (k == 'c' || k == 'h' || k == 'l' || k == 'd') {
    assign(g, k == 'c' ? vision::ColourClass::Criminal
              : k == 'h' ? vision::ColourClass::Hostage
              : k == 'l' ? vision::ColourClass::Line
                         : vision::ColourClass::Door);
  } else if (k == 's') {
    save(g);
  }
  std::fflush(stdout);
  return true;
}

}  // namespace

// Qt aborts the process (SIGABRT) when it finds no display; say so first.
void require_display() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 && *x11) || (wayland && *wayland)) return;
  throw InputError(
      "calibrate: no display (DISPLAY is not set), and the click window needs one; without a display, sample "
      "headless: robocop calibrate IMAGE --at X,Y --class NAME [--at X,Y --class NAME ...] --out colours.yaml");
}

void run_window(const CalibrateArgs& a, const std::vector<cv::Mat>& images, vision::SampleStat stat) {
  Gui g;
  g.args = &a;
  g.images = &images;
  g.set = starting_set(a);
  if (a.tolerance) g.set.tolerance = *a.tolerance;
  g.stat = stat;
  const char* window = "robocop calibrate";
  try {
    cv::namedWindow(window, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("calibrate: cannot open a window (" + e.msg + "); use --at X,Y --class NAME without a display");
  }
  cv::setMouseCallback(window, on_mouse, &g);
  std::printf("window open: click a pixel or drag a rectangle, then press c (criminal), h (hostage), l (line) or d "
              "(door)\n");
  std::fflush(stdout);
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
    if (!on_key(g, key & 0xFF)) break;
    g.dirty = true;
  }
  cv::destroyAllWindows();
  if (g.changed) std::printf("quit with unsaved samples (press s to save before q)\n");
}

}  // namespace robocop::cli
