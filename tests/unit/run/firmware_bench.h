// The robot firmware ELF under simavr on a real pseudo-terminal, paced to the
// wall clock on a thread of its own and sampled every millisecond: what the
// motors and the gun do, stamped with steady_clock — the clock `robocop run`
// stamps its steps and events with, in this process or in another (Linux's
// CLOCK_MONOTONIC is system-wide). The host under test opens port(), a
// symlink to the present pty, as it would open /dev/serial/by-id/... of a
// USB adapter: after reopen_pty() the link points at the new terminal.
// Faults run on the bench's thread between two slices; each call returns the
// steady time of the first sample taken after it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fil/paced_firmware.h"
#include "run/frame_feed.h"

namespace robocop::testing {

class FirmwareBench {
public:
  struct Sample {
    double t_s;
    double left, right;
    int shots;  // trigger edges so far
  };

  FirmwareBench(const std::string& elf, const std::filesystem::path& dir, LineSensorReadings sensors)
      : firmware_(elf), link_((dir / "robot-tty").string()) {
    firmware_.set_line_sensors(sensors);
    point_link();
    thread_ = std::thread([this] { loop(); });
  }
  ~FirmwareBench() {
    stop_ = true;
    thread_.join();
  }

  const std::string& port() const { return link_; }

  double drop_pty() { return act(Action::Drop); }
  double reopen_pty() { return act(Action::Reopen); }
  double restart_firmware() { return act(Action::Restart); }

  std::vector<Sample> samples() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return samples_;
  }
  // The first sample time >= from_s with both duties 0 (infinity if none).
  double first_stop(double from_s) const {
    for (const Sample& x : samples())
      if (x.t_s >= from_s && x.left == 0.0 && x.right == 0.0) return x.t_s;
    return std::numeric_limits<double>::infinity();
  }
  // The first sample time >= from_s with a duty other than 0 (infinity if none).
  double first_drive(double from_s) const {
    for (const Sample& x : samples())
      if (x.t_s >= from_s && (x.left != 0.0 || x.right != 0.0)) return x.t_s;
    return std::numeric_limits<double>::infinity();
  }
  // Trigger edges in (t0, t1].
  int shots_between(double t0, double t1) const {
    int a = 0, b = 0;
    for (const Sample& x : samples()) {
      if (x.t_s <= t0) a = x.shots;
      if (x.t_s <= t1) b = x.shots;
    }
    return b - a;
  }
  bool drove_between(double t0, double t1) const {
    for (const Sample& x : samples())
      if (x.t_s >= t0 && x.t_s <= t1 && (x.left != 0.0 || x.right != 0.0)) return true;
    return false;
  }
  bool ever_drove() const {
    for (const Sample& x : samples())
      if (x.left != 0.0 || x.right != 0.0) return true;
    return false;
  }

private:
  enum class Action { None, Drop, Reopen, Restart };

  void point_link() {
    const std::string tmp = link_ + ".new";
    std::filesystem::remove(tmp);
    std::filesystem::create_symlink(firmware_.pty_path(), tmp);
    std::filesystem::rename(tmp, link_);
  }

  double act(Action a) {
    std::unique_lock<std::mutex> lock(mutex_);
    pending_ = a;
    done_.wait(lock, [this] { return pending_ == Action::None; });
    return acted_at_;
  }

  void loop() {
    double t = 0.0;
    firmware_.start();
    while (!stop_) {
      t += kSliceS;
      firmware_.run_to(t);
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_ != Action::None) {
        if (pending_ == Action::Drop) firmware_.drop_pty();
        if (pending_ == Action::Reopen) {
          firmware_.reopen_pty();
          point_link();
        }
        if (pending_ == Action::Restart) firmware_.restart_firmware();
      }
      samples_.push_back({run::steady_s(), firmware_.left_duty(), firmware_.right_duty(), firmware_.shots()});
      if (pending_ != Action::None) {
        acted_at_ = samples_.back().t_s;  // the first sample after the fault
        pending_ = Action::None;
        done_.notify_all();
      }
    }
  }

  static constexpr double kSliceS = 0.001;  // one sample per millisecond
  fil::PacedFirmware firmware_;
  std::string link_;
  mutable std::mutex mutex_;
  std::condition_variable done_;
  std::vector<Sample> samples_;
  Action pending_ = Action::None;
  double acted_at_ = 0.0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace robocop::testing
