#include "report/live_view.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "report/record_files.h"

namespace robocop::report {

namespace {

constexpr int kPollMs = 1;           // the shortest waitKey: let the window draw, read a key
constexpr int kPausedPollMs = 30;    // while paused: ~30 checks a second is responsive enough
constexpr int kKeyEsc = 27;
const cv::Scalar kPausedColour{0, 230, 255};  // the "paused" banner: the overlay's yellow…
constexpr int kBanner_px = 36;                // …on a black band this high across the top…
constexpr int kBannerLeft_px = 12;            // …its text this far in
constexpr double kBannerFont = 0.6;

// ":0", ":1.0", "unix:2": a local display, by its number; -1 for a remote one.
int local_display_number(const std::string& display) {
  std::string_view d = display;
  if (d.starts_with("unix:")) d.remove_prefix(4);
  if (!d.starts_with(":")) return -1;
  d.remove_prefix(1);
  int n = 0;
  size_t i = 0;
  for (; i < d.size() && d[i] >= '0' && d[i] <= '9'; ++i) n = n * 10 + (d[i] - '0');
  return i == 0 ? -1 : n;
}

}  // namespace

std::string LiveView::display_problem() {
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform && std::string_view(platform) == "offscreen") return {};
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return "no display ($DISPLAY is not set): run it on a desktop, or under Xvfb";
  const int n = local_display_number(display);
  if (n >= 0 && !std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n)))
    return std::string("no display: nothing serves DISPLAY=") + display + " (no /tmp/.X11-unix/X" + std::to_string(n) +
           ")";
  return {};
}

LiveView::LiveView(LiveViewOptions options) : options_(std::move(options)) {
  if (const std::string why = display_problem(); !why.empty()) throw std::runtime_error(why);
  try {
    cv::namedWindow(options_.title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot open a window (" + e.msg + ")");
  }
}

LiveView::~LiveView() {
  try {
    cv::destroyWindow(options_.title);
    cv::waitKey(kPollMs);  // lets the GUI thread take the window down
  } catch (const cv::Exception&) {
    // already gone (closed by the user)
  }
}

bool LiveView::window_closed() const { return cv::getWindowProperty(options_.title, cv::WND_PROP_VISIBLE) < 1; }

bool LiveView::handle_key(int key, const cv::Mat& shown) {
  if (key < 0) return false;
  const int k = key & 0xFF;
  if (k == 'q' || k == kKeyEsc) return true;
  if (k == ' ') {
    paused_ = !paused_;
    paced_ = false;  // the wall clock starts again from here
  } else if (k == 's') {
    const std::string name = "view-" + std::to_string(1000000 + shown_).substr(1) + ".png";
    const std::string path = (std::filesystem::path(options_.save_dir) / name).string();
    write_image_atomically(path, shown);
    saved_.push_back(path);
    std::fprintf(stderr, "live view: saved %s\n", path.c_str());
  }
  return false;
}

bool LiveView::wait_paused(const cv::Mat& shown) {
  cv::Mat banner = shown.clone();
  cv::rectangle(banner, cv::Rect(0, 0, banner.cols, kBanner_px), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(banner, "PAUSED (space: resume, s: save, q: quit)", {kBannerLeft_px, kBanner_px - kBannerLeft_px},
              cv::FONT_HERSHEY_SIMPLEX, kBannerFont, kPausedColour, 2, cv::LINE_AA);
  cv::imshow(options_.title, banner);
  while (paused_) {
    if (handle_key(cv::waitKey(kPausedPollMs), shown)) return true;
    if (window_closed()) return true;
  }
  cv::imshow(options_.title, shown);
  return false;
}

ViewAction LiveView::show(const cv::Mat& annotated, double time_s) {
  ++shown_;
  cv::imshow(options_.title, annotated);
  if (!paced_) {
    paced_ = true;
    wall0_ = std::chrono::steady_clock::now();
    run0_s_ = time_s;
  }
  int wait_ms = kPollMs;
  if (options_.speed > 0) {
    const auto due = wall0_ + std::chrono::duration<double>((time_s - run0_s_) / options_.speed);
    const auto ahead = std::chrono::duration_cast<std::chrono::milliseconds>(due - std::chrono::steady_clock::now());
    wait_ms = std::max(kPollMs, static_cast<int>(ahead.count()));
  }
  if (handle_key(cv::waitKey(wait_ms), annotated)) return ViewAction::Quit;
  if (paused_ && wait_paused(annotated)) return ViewAction::Quit;
  if (window_closed()) return ViewAction::Quit;
  return ViewAction::Continue;
}

}  // namespace robocop::report
