// The camera on a thread of its own, so that the control loop never blocks
// inside cv::VideoCapture: it waits for the next frame with a timeout, and a
// camera that stalls shows up as a timeout the loop can act on.
//
// The thread reads frames from an io::CameraSource as fast as the source
// gives them; a file or an image sequence (not live) is played at its fps(),
// frame n due at start + n / fps, as a camera would deliver it. Each frame is
// stamped with steady_clock when it was read (the capture time at the
// edge). Only the newest frame waits for the loop: one the loop had not
// taken when the next arrived is dropped and counted, so a slow step never
// makes the loop fall further behind the camera. next() hands over frames in
// order of capture, each once. After the source ends, next() reports Ended
// (once the last frame was taken) with the source's reason. The destructor
// stops the thread; it waits for a read in progress (a stream's read is
// bounded by its read timeout, see camera_source.h).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>

#include "io/camera_source.h"

namespace robocop::run {

double steady_s();  // steady_clock now [s], the clock of every time stamp here

class FrameFeed {
public:
  explicit FrameFeed(io::CameraSource& camera);
  ~FrameFeed();
  FrameFeed(const FrameFeed&) = delete;
  FrameFeed& operator=(const FrameFeed&) = delete;

  enum class Result { Frame, Timeout, Ended };
  // Waits at most timeout_s for a frame not yet returned; on Frame, `frame`
  // holds it and `capture_s` its steady_clock time stamp.
  Result next(cv::Mat& frame, double& capture_s, double timeout_s);

  // steady_clock time at which the thread started reading: a file's frame n
  // is due start_s() + n / fps.
  double start_s() const;
  std::uint64_t captured() const;
  std::uint64_t dropped() const;
  std::string end_reason() const;

private:
  void capture();

  io::CameraSource& camera_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  cv::Mat slot_;            // newest frame not yet taken (guarded by mutex_)
  double slot_time_s_ = 0.0;
  double start_s_ = 0.0;
  bool slot_full_ = false;
  bool ended_ = false;
  bool stop_ = false;
  std::uint64_t captured_ = 0, dropped_ = 0;
  std::string end_reason_;
  std::thread thread_;
};

}  // namespace robocop::run
