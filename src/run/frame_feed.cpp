// The camera's own thread, see frame_feed.h.
#include "run/frame_feed.h"

#include <chrono>

namespace robocop::run {

double steady_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

FrameFeed::FrameFeed(io::CameraSource& camera) : camera_(camera) {
  thread_ = std::thread([this] { capture(); });
}

FrameFeed::~FrameFeed() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FrameFeed::capture() {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    start_s_ = std::chrono::duration<double>(start.time_since_epoch()).count();
  }
  const bool paced = !camera_.live();
  const double period_s = 1.0 / camera_.fps();
  cv::Mat grabbed;
  for (std::uint64_t n = 0;; ++n) {
    if (paced) {
      const auto due = start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(static_cast<double>(n) * period_s));
      std::unique_lock<std::mutex> lock(mutex_);
      if (changed_.wait_until(lock, due, [this] { return stop_; })) return;
    }
    const bool ok = camera_.read(grabbed);
    const double stamp = steady_s();
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    if (!ok) {
      ended_ = true;
      end_reason_ = camera_.end_reason();
      changed_.notify_all();
      return;
    }
    if (slot_full_) ++dropped_;
    cv::swap(slot_, grabbed);  // the loop's old buffer comes back for the next read
    slot_time_s_ = stamp;
    slot_full_ = true;
    ++captured_;
    changed_.notify_all();
  }
}

FrameFeed::Result FrameFeed::next(cv::Mat& frame, double& capture_s, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  if (!changed_.wait_until(lock, until, [this] { return slot_full_ || ended_; })) return Result::Timeout;
  if (!slot_full_) return Result::Ended;
  cv::swap(frame, slot_);
  capture_s = slot_time_s_;
  slot_full_ = false;
  return Result::Frame;
}

double FrameFeed::start_s() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return start_s_;
}

std::uint64_t FrameFeed::captured() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return captured_;
}

std::uint64_t FrameFeed::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::string FrameFeed::end_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return end_reason_;
}

}  // namespace robocop::run
