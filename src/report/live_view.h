// The live view: a window (OpenCV highgui, Qt) that shows each annotated
// frame (frame_annotator.h) as a run goes, for the simulator and a real robot.
//
// Keys: space pauses and resumes (the run waits inside show() while paused,
// keys still work), s saves the frame shown as PNG into save_dir
// (view-NNNNNN.png, NNNNNN = the frames shown so far), q or Esc quits (show()
// returns Quit; the caller stops the robot and ends the run cleanly), and
// closing the window quits too. With speed > 0 the view holds each frame
// until the run's time catches up with the wall clock times `speed` (1: real
// time); 0 shows frames as fast as they come.
//
// Nothing touches highgui until a LiveView is made, so headless runs never
// load a GUI. display_problem() says, before any window is tried, why none
// could open here (no $DISPLAY, or a local X display whose socket is
// missing): Qt aborts the process when it cannot reach a display, so callers
// check first and report the reason as bad input. The window is made with
// WINDOW_AUTOSIZE | WINDOW_GUI_NORMAL: the image at the window's origin, 1:1.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace robocop::report {

enum class ViewAction { Continue, Quit };

struct LiveViewOptions {
  std::string title = "robocop";  // the window's title (xdotool finds it by this)
  std::string save_dir = ".";     // where s saves frames
  double speed = 1.0;             // multiple of real time; 0: as fast as frames come
};

class LiveView {
public:
  // "" when a window can open here; else the reason, e.g. "no display ($DISPLAY is not set)".
  static std::string display_problem();

  // Opens the window; throws std::runtime_error with display_problem() or OpenCV's reason.
  explicit LiveView(LiveViewOptions options);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  // Shows the frame of run time `time_s` and handles the keys.
  ViewAction show(const cv::Mat& annotated, double time_s);

  const std::vector<std::string>& saved() const { return saved_; }
  bool paused() const { return paused_; }

private:
  // Handles one key; true when it asks to quit.
  bool handle_key(int key, const cv::Mat& shown);
  bool wait_paused(const cv::Mat& shown);
  bool window_closed() const;

  LiveViewOptions options_;
  std::vector<std::string> saved_;
  long long shown_ = 0;
  bool paused_ = false;
  bool paced_ = false;
  std::chrono::steady_clock::time_point wall0_;
  double run0_s_ = 0.0;
};

}  // namespace robocop::report
