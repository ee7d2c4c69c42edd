// The real robot's loop (run/run_loop.h) against its faults, with no mocks:
// the real firmware ELF under simavr on a real pseudo-terminal (the bench,
// sampled every millisecond), io::LinkChannel over io::SerialPort, and
// cv::VideoCapture on real MJPG files or a real MJPEG-over-HTTP stream. The
// controller is a scripted one (drive at 0.5, pull the trigger on every
// frame), so that every wheel duty and shot is expected.
// "Stopped" means both PWM duties on the firmware's pins at 0, measured on the
// bench; the bound is the firmware's 0.3 s failsafe.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "firmware_bench.h"
#include "io/camera_source.h"
#include "io/mjpeg_server.h"
#include "run/run_loop.h"
#include "../../common/test_media.h"

#include <opencv2/imgcodecs.hpp>

namespace {

namespace fs = std::filesystem;
using robocop::run::steady_s;
using robocop::testing::FirmwareBench;

constexpr double kFps = 30.0;
constexpr double kStopBound_s = 0.300;  // the firmware's failsafe: the most a fault may take to stop the motors
constexpr double kSensorReadMax_s = 0.030;  // a READ_SENSORS round trip: at most one reply window (LinkConfig)
constexpr double kTriggerEdge_s = 0.002;  // a FIRE acknowledged at t raised the trigger by t + 2 ms (two bench slices)
const robocop::LineSensorReadings kOnLine{120, 120, 900, 120, 120};

// Drives at 0.5 on both wheels; fires on every new frame when `fire`;
// sleeps `stall_s` once at its `stall_at`-th step (a stalled loop).
class Scripted final : public robocop::robot::Controller {
public:
  explicit Scripted(bool fire, int stall_at = -1, double stall_s = 0.0)
      : fire_(fire), stall_at_(stall_at), stall_s_(stall_s) {}
  robocop::robot::Command step(const robocop::robot::Observation& obs) override {
    if (steps_++ == stall_at_) std::this_thread::sleep_for(std::chrono::duration<double>(stall_s_));
    robocop::robot::Command c;
    c.left = c.right = 0.5;
    c.fire = fire_ && obs.new_frame;
    return c;
  }
  std::string name() const override { return "scripted"; }

private:
  bool fire_;
  int stall_at_;
  double stall_s_;
  int steps_ = 0;
};

struct Steps {
  std::mutex m;
  std::vector<robocop::run::StepRecord> records;
  std::vector<double> sent_s;  // steady time each step's command was acknowledged (hook time)
};

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("robocop_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Rig {
  fs::path dir;
  FirmwareBench bench;
  robocop::robot::CameraParams camera;
  explicit Rig(const std::string& name) : dir(temp_dir(name)), bench(ROBOCOP_FW_ELF, dir, kOnLine) {}
  ~Rig() { fs::remove_all(dir); }
};

robocop::run::RunReport run_loop(robocop::io::CameraSource& cam, const std::string& port, robocop::robot::Controller& c,
                                 Steps& steps, double seconds) {
  robocop::run::FrameFeed feed(cam);
  robocop::run::LinkChannel link(port, 115200, [](const std::string& s) { std::printf("  run: %s\n", s.c_str()); });
  robocop::run::RunParams params;
  params.seconds = seconds;
  robocop::run::RunLoop loop(feed, link, c, params, [](const std::string& s) { std::printf("  run: %s\n", s.c_str()); });
  loop.on_step([&steps](const robocop::run::StepRecord& r) {
    std::lock_guard<std::mutex> lock(steps.m);
    steps.records.push_back(r);
    steps.sent_s.push_back(steady_s());
  });
  return loop.run();
}

}  // namespace

// A stream that stops sending: the wheels stop within the failsafe bound of
// the frame that did not come, no shot follows the last frame's, and the
// robot drives again when frames return.
TEST(RunFaults, CameraStallStopsTheWheelsAndNeverFiresThenResumes) {
  Rig rig("stall");
  robocop::io::MjpegServer server(0);
  std::atomic<bool> publishing{true}, done{false};
  std::atomic<double> last_published_s{0.0}, resumed_s{0.0};
  std::thread camera([&] {
    std::vector<std::uint8_t> jpeg;
    for (int i = 0; !done; ++i) {
      const double t = steady_s();
      if (publishing) {
        cv::imencode(".jpg", robocop::testing::test_frame(i, 320, 240), jpeg);
        server.publish(jpeg);
        last_published_s = t;
      }
      std::this_thread::sleep_until(std::chrono::steady_clock::now() + std::chrono::milliseconds(33));
    }
  });
  robocop::io::CameraSource cam(server.url(), rig.camera);
  std::thread faults([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    publishing = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(400));  // past the run's 0.2 s, short of the mission's 0.5 s
    resumed_s = steady_s();
    publishing = true;
  });
  Scripted firing(true);
  Steps steps;
  const auto report = run_loop(cam, rig.bench.port(), firing, steps, 3.0);
  faults.join();
  done = true;
  camera.join();
  // The last frame before the stall, as the loop saw it.
  double last_capture = 0.0, last_sent = 0.0;
  for (std::size_t i = 0; i < steps.records.size(); ++i) {
    if (steps.records[i].capture_steady_s > 0 && steps.records[i].capture_steady_s < resumed_s) {
      last_capture = steps.records[i].capture_steady_s;
      last_sent = steps.sent_s[i];
    }
  }
  ASSERT_GT(last_capture, 0.0);
  const double fault = last_capture + 1.0 / kFps;  // the frame that did not come was due then
  const double stop_at = rig.bench.first_stop(fault);
  const int stall_shots = rig.bench.shots_between(last_sent + kTriggerEdge_s, resumed_s);
  std::printf("camera stall: wheels at 0 %.1f ms after the missing frame was due; %d shots during the stall\n",
              (stop_at - fault) * 1e3, stall_shots);
  EXPECT_LE(stop_at - fault, kStopBound_s);
  EXPECT_FALSE(rig.bench.drove_between(stop_at, resumed_s)) << "the wheels must stay stopped while frames are missing";
  EXPECT_EQ(stall_shots, 0) << "no shot after the last fresh frame's";
  EXPECT_EQ(report.camera_stalls, 1);
  EXPECT_TRUE(rig.bench.drove_between(resumed_s + 0.1, resumed_s + 1.0)) << "frames came back: the robot drives again";
  EXPECT_GT(report.channel.shots, 10u);
}

// The pty closes (an unplugged USB adapter): the firmware's failsafe stops
// the motors within 0.3 s of the drop; the run reopens the port by its path
// with backoff when a terminal is there again and drives on.
TEST(RunFaults, LinkDropStopsReconnectsAndResumes) {
  Rig rig("drop");
  const fs::path video = rig.dir / "drive.avi";
  robocop::testing::write_test_video(video, 150, 0, kFps);  // 5 s
  robocop::io::CameraSource cam(video.string(), rig.camera);
  double dropped = 0.0, reopened = 0.0;
  std::thread faults([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
    dropped = rig.bench.drop_pty();
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
    reopened = rig.bench.reopen_pty();
  });
  Scripted driver(false);
  Steps steps;
  const auto report = run_loop(cam, rig.bench.port(), driver, steps, 4.5);
  faults.join();
  ASSERT_TRUE(rig.bench.drove_between(dropped - 0.3, dropped)) << "premise: driving when the link dropped";
  const double stop_at = rig.bench.first_stop(dropped);
  std::printf("link drop: wheels at 0 %.1f ms after the pty closed; back %.0f ms after it reopened\n",
              (stop_at - dropped) * 1e3, (rig.bench.first_drive(reopened) - reopened) * 1e3);
  EXPECT_LE(stop_at - dropped, kStopBound_s);
  EXPECT_FALSE(rig.bench.drove_between(stop_at, reopened)) << "stopped while the link is down";
  // Backoff: attempts at most max_backoff_s (1 s) apart, plus a reply window.
  EXPECT_LE(rig.bench.first_drive(reopened) - reopened, 1.2);
  EXPECT_EQ(report.channel.link_drops, 1);
  EXPECT_EQ(report.channel.reconnects, 1);
  EXPECT_EQ(report.end_reason, "--seconds reached");
  EXPECT_TRUE(report.stop_sent);
}

// The firmware restarts (a reset or brown-out; simavr restarted, its
// counters from zero, the pty kept): the run notices it from the frame
// counter, and the robot drives again at the next command.
TEST(RunFaults, FirmwareResetIsDetectedAndTheRobotDrivesOn) {
  Rig rig("reset");
  const fs::path video = rig.dir / "drive.avi";
  robocop::testing::write_test_video(video, 120, 0, kFps);
  robocop::io::CameraSource cam(video.string(), rig.camera);
  double reset = 0.0;
  std::thread faults([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    reset = rig.bench.restart_firmware();
  });
  Scripted driver(false);
  Steps steps;
  const auto report = run_loop(cam, rig.bench.port(), driver, steps, 3.5);
  faults.join();
  const double back = rig.bench.first_drive(reset);
  std::printf("firmware reset: driving again %.1f ms after the restart; detected %d time(s)\n", (back - reset) * 1e3,
              report.channel.firmware_resets);
  EXPECT_EQ(rig.bench.first_stop(reset), reset) << "a restarted firmware holds the motors stopped at once";
  EXPECT_LE(back - reset, 0.2) << "the next commands drive again";
  EXPECT_EQ(report.channel.firmware_resets, 1);
  EXPECT_EQ(report.channel.link_drops, 0);
}

// The loop itself stalls for 0.5 s (a step that hangs): the firmware's
// failsafe stops the motors 0.3 s after the last command, the run says so
// when it resumes, and drives on.
TEST(RunFaults, StalledLoopIsStoppedByTheFailsafeAndReported) {
  Rig rig("loopstall");
  const fs::path video = rig.dir / "drive.avi";
  robocop::testing::write_test_video(video, 120, 0, kFps);
  robocop::io::CameraSource cam(video.string(), rig.camera);
  Scripted stalling(false, 40, 0.5);  // the 41st step hangs for 0.5 s
  Steps steps;
  const auto report = run_loop(cam, rig.bench.port(), stalling, steps, 3.5);
  ASSERT_GT(steps.sent_s.size(), 41u);
  // The firmware last heard from the run when the stalled step read its
  // sensors, just after the 40th step's command.
  const double last_before = steps.sent_s[39];
  const double stop_at = rig.bench.first_stop(last_before);
  std::printf("loop stall: motors stopped by the failsafe %.1f ms after the last command; %d stall(s) reported, "
              "longest %.0f ms\n",
              (stop_at - last_before) * 1e3, report.loop_stalls, report.longest_stall_s * 1e3);
  EXPECT_LE(stop_at - last_before, kStopBound_s + kSensorReadMax_s);
  EXPECT_GE(stop_at - last_before, 0.25) << "the failsafe, not the run, stopped it";
  EXPECT_EQ(report.loop_stalls, 1);
  EXPECT_GE(report.longest_stall_s, 0.5);
  EXPECT_TRUE(report.channel.failsafe_seen) << "the run asked the firmware and it reported its failsafe";
  EXPECT_TRUE(rig.bench.drove_between(steps.sent_s[40], steps.sent_s[40] + 0.1)) << "and drives on after it";
}
