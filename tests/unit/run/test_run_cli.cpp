// `robocop run` end to end, as a separate process: the real mission on real
// MJPG files (cv::VideoCapture), the real firmware under simavr on a real
// pty (the bench, in this process), the CLI's signal handling and its bad
// input. The robot is put down on the line (the centre sensor reads 900),
// so the mission starts at once and drives (its first station turns in
// place): every fault below hits a moving robot. Times come from run's
// --json (steady_clock stamps) and the bench's samples, on the same clock.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "../../common/child_process.h"
#include "../../common/test_media.h"
#include "common/errors.h"
#include "firmware_bench.h"
#include "io/serial_port.h"

namespace {

namespace fs = std::filesystem;
using robocop::run::steady_s;
using robocop::testing::ChildProcess;
using robocop::testing::FirmwareBench;

constexpr double kFps = 30.0;
constexpr double kStopBound_s = 0.300;  // the firmware's failsafe: the most a fault may take to stop the motors
const robocop::LineSensorReadings kOnLine{120, 120, 900, 120, 120};
const std::string kRobot = std::string(ROBOCOP_SOURCE_DIR) + "/tests/data/robots/good/default.yaml";

struct Rig {
  fs::path dir;
  FirmwareBench bench;
  explicit Rig(const std::string& name)
      : dir(fs::temp_directory_path() / ("robocop_runcli_" + name + "_" + std::to_string(::getpid()))),
        bench(ROBOCOP_FW_ELF, make(dir), kOnLine) {}
  ~Rig() { fs::remove_all(dir); }
  static fs::path make(const fs::path& d) {
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }
  ChildProcess run(const std::vector<std::string>& args) const {
    return ChildProcess(ROBOCOP_EXE, args, (dir / "out.txt").string(), (dir / "err.txt").string());
  }
  std::string video(const std::string& name, int distinct, int frozen) const {
    const fs::path p = dir / name;
    robocop::testing::write_test_video(p, distinct, frozen, kFps);
    return p.string();
  }
};

// A camera calibration file (robocop camera-calibrate's OpenCV FileStorage
// YAML) of a w x h camera with a webcam's barrel distortion.
void write_calibration(const fs::path& p, int w, int h) {
  std::ofstream(p) << "%YAML:1.0\n---\nimage_width: " << w << "\nimage_height: " << h
                   << "\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ " << 0.87 * w
                   << ", 0., " << w / 2.0 - 0.5 << ", 0., " << 0.87 * w << ", " << h / 2.0 - 0.5
                   << ", 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
                   << "   data: [ -0.2, 0.05, 0., 0., 0. ]\nrms_px: 0.1\nboard: \"9x6\"\nsquare_m: 0.025\nimages_used: 15\n";
}

nlohmann::json parse_json(const ChildProcess& c) {
  try {
    return nlohmann::json::parse(c.out());
  } catch (const std::exception&) {
    ADD_FAILURE() << "not JSON:\n" << c.out() << "\nstderr:\n" << c.err();
    return {};
  }
}

}  // namespace

// The video ends (frames stop): the robot is stopped within 0.3 s of the
// frame that did not come, and nothing is fired after it.
TEST(RunCli, VideoThatEndsStopsTheRobot) {
  Rig rig("end");
  const std::string video = rig.video("end.avi", 90, 0);  // 3 s
  ChildProcess run = rig.run({"run", "--robot", kRobot, "--camera", video, "--serial", rig.bench.port(), "--json"});
  ASSERT_EQ(run.wait(30.0), 0) << run.err();
  const auto j = parse_json(run);
  EXPECT_EQ(j.value("end_reason", ""), "camera: end of the video file");
  const double fault = j.value("camera_start_steady_s", 0.0) + 90 / kFps;  // frame 90 was due then, and never came
  ASSERT_TRUE(rig.bench.drove_between(fault - 0.5, fault)) << "premise: the mission was driving\n" << run.err();
  const double stop_at = rig.bench.first_stop(fault - 1.0 / kFps);
  std::printf("video end: wheels at 0 %.1f ms after the missing frame was due; latency median %.2f ms, p99 %.2f ms\n",
              (stop_at - fault) * 1e3, j["latency_ms"].value("median", 0.0), j["latency_ms"].value("p99", 0.0));
  EXPECT_LE(stop_at - fault, kStopBound_s);
  EXPECT_FALSE(rig.bench.drove_between(stop_at, steady_s()));
  EXPECT_EQ(rig.bench.shots_between(fault, steady_s()), 0);
  EXPECT_TRUE(j.value("stop_sent", false));
  EXPECT_GE(j.value("frames", 0), 85);
}

// The camera freezes (the same picture over and over): the mission halts
// after 8 identical frames, the run stops the robot, within 0.3 s of the
// first repeated frame.
TEST(RunCli, FrozenVideoHaltsTheMissionAndStopsTheRobot) {
  Rig rig("frozen");
  const std::string video = rig.video("frozen.avi", 60, 60);  // 2 s live, then 2 s of one picture
  ChildProcess run = rig.run({"run", "--robot", kRobot, "--camera", video, "--serial", rig.bench.port(), "--json"});
  ASSERT_EQ(run.wait(30.0), 0) << run.err();
  const auto j = parse_json(run);
  EXPECT_EQ(j.value("end_reason", ""), "mission halted: camera frames frozen");
  const double fault = j.value("camera_start_steady_s", 0.0) + 60 / kFps;  // the first repeated frame
  ASSERT_TRUE(rig.bench.drove_between(fault - 0.5, fault)) << "premise: the mission was driving\n" << run.err();
  const double stop_at = rig.bench.first_stop(fault);
  std::printf("frozen camera: wheels at 0 %.1f ms after the first repeated frame\n", (stop_at - fault) * 1e3);
  EXPECT_LE(stop_at - fault, kStopBound_s);
  EXPECT_FALSE(rig.bench.drove_between(stop_at, steady_s()));
  EXPECT_EQ(rig.bench.shots_between(fault, steady_s()), 0);
}

// SIGTERM and Ctrl-C (SIGINT): a stop is sent at once, the port is closed
// (another program can lock it right away) and the run exits 0.
TEST(RunCli, SignalsSendAStopAndCloseThePort) {
  for (const int sig : {SIGTERM, SIGINT}) {
    Rig rig(sig == SIGTERM ? "term" : "int");
    const std::string video = rig.video("long.avi", 300, 0);  // 10 s
    ChildProcess run = rig.run({"run", "--robot", kRobot, "--camera", video, "--serial", rig.bench.port(), "--json"});
    std::this_thread::sleep_for(std::chrono::milliseconds(3000));
    const double sent = steady_s();
    run.signal(sig);
    ASSERT_EQ(run.wait(10.0), 0) << run.err();
    const auto j = parse_json(run);
    EXPECT_EQ(j.value("end_reason", ""), "stop requested (signal)");
    EXPECT_TRUE(j.value("stop_sent", false));
    ASSERT_TRUE(rig.bench.drove_between(sent - 0.5, sent)) << "premise: the mission was driving\n" << run.err();
    const double stop_at = rig.bench.first_stop(sent);
    std::printf("%s: wheels at 0 %.1f ms after the signal\n", sig == SIGTERM ? "SIGTERM" : "SIGINT", (stop_at - sent) * 1e3);
    EXPECT_LE(stop_at - sent, 0.1) << "the loop looks at the signal at least every poll (50 ms)";
    EXPECT_NO_THROW(robocop::io::SerialPort(rig.bench.port(), 115200)) << "the port was closed and unlocked";
  }
}

// Bad input of every kind: a message naming it, exit 2, and the robot never
// moved (the firmware holds its motors stopped until a wheel command).
TEST(RunCli, BadInputExitsTwoBeforeAnythingMoves) {
  Rig rig("bad");
  const std::string video = rig.video("ok.avi", 10, 0);
  const fs::path big = rig.dir / "big.avi";
  robocop::testing::write_test_video(big, 5, 0, kFps, 640, 480);
  const fs::path colours = rig.dir / "colours.yaml";
  std::ofstream(colours) << "format: robocop-colours\nversion: 1\nmodel: chroma\nsamples: 3\n";
  const fs::path calib640 = rig.dir / "camera640.yaml", garbled = rig.dir / "garbled.yaml";
  write_calibration(calib640, 640, 480);
  std::ofstream(garbled) << "image_width: [640\n";
  const std::string broken_robot = std::string(ROBOCOP_SOURCE_DIR) + "/tests/data/robots/broken/hfov_180.yaml";
  int master = -1, slave = -1;
  ASSERT_EQ(::openpty(&master, &slave, nullptr, nullptr, nullptr), 0);  // a terminal where nobody answers
  const std::string silent = ::ttyname(slave);
  robocop::io::SerialPort holder(rig.bench.port(), 115200);  // another program holds the robot's port
  const std::string port = rig.bench.port();
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"--robot", "/nonexistent/robot.yaml", "--camera", video, "--serial", port}, "/nonexistent/robot.yaml"},
      {{"--robot", broken_robot, "--camera", video, "--serial", port}, "camera.hfov_deg: got 180"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--colours", colours.string()}, "colours.yaml"},
      {{"--robot", kRobot, "--camera", "/dev/video97", "--serial", port}, "camera '/dev/video97' (camera device): does not open"},
      {{"--robot", kRobot, "--camera", (rig.dir / "none.avi").string(), "--serial", port}, "none.avi': no such video file"},
      {{"--robot", kRobot, "--camera", big.string(), "--serial", port}, "gives 640x480 frames, the robot file's camera is 320x240"},
      {{"--robot", kRobot, "--camera", video, "--serial", "/nonexistent/ttyUSB9"}, "serial port '/nonexistent/ttyUSB9': No such file"},
      {{"--robot", kRobot, "--camera", video, "--serial", port}, "busy: another program holds it"},
      {{"--robot", kRobot, "--camera", video, "--serial", silent}, "no robot firmware answered within 2.00 s"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--baud", "1234"}, "baud rate 1234 is not a standard rate"},
      {{"--robot", kRobot, "--camera", video}, "--serial: required"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--line", "wobbly"}, "--line"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--camera-calib", calib640.string()},
       "camera640.yaml: the calibration is of 640x480 images, the camera's are 320x240"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--camera-calib", garbled.string()},
       "garbled.yaml: not an OpenCV FileStorage YAML file"},
      {{"--robot", kRobot, "--camera", video, "--serial", port, "--camera-calib", (rig.dir / "none.yaml").string()},
       "none.yaml: no such calibration file"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"run"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ChildProcess run = rig.run(args);
    EXPECT_EQ(run.wait(20.0), 2) << c.expect << "\n" << run.err();
    EXPECT_NE(run.err().find(c.expect), std::string::npos) << "expected '" << c.expect << "' in:\n" << run.err();
  }
  ::close(master);
  ::close(slave);
  EXPECT_FALSE(rig.bench.ever_drove()) << "bad input must stop the run before any wheel command";
}

// --dry-run: perception and the mission on a recorded video, each command
// printed, no port opened.
TEST(RunCli, DryRunPrintsWhatItWouldCommand) {
  Rig rig("dry");
  const std::string video = rig.video("dry.avi", 45, 0);
  ChildProcess run = rig.run({"run", "--robot", kRobot, "--camera", video, "--dry-run", "--sensors", "120,120,900,120,120"});
  ASSERT_EQ(run.wait(30.0), 0) << run.err();
  const std::string out = run.out();
  int lines = 0, moving = 0;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.find("would command: left") == std::string::npos) continue;
    ++lines;
    if (line.find("left +0.000 right +0.000") == std::string::npos) ++moving;
  }
  EXPECT_GE(lines, 40) << out;
  EXPECT_GT(moving, 10) << "on the line, the mission drives" << out;
  EXPECT_NE(out.find("result: camera: end of the video file"), std::string::npos) << out;
  EXPECT_FALSE(rig.bench.ever_drove());
}

// --camera-calib of the robot file's camera resolution: taken (printed), and
// the mission runs through it.
TEST(RunCli, DryRunTakesACameraCalibrationOfTheCamerasResolution) {
  Rig rig("calib");
  const std::string video = rig.video("calib.avi", 20, 0);
  const fs::path calib = rig.dir / "camera320.yaml";
  write_calibration(calib, 320, 240);
  ChildProcess run = rig.run({"run", "--robot", kRobot, "--camera", video, "--dry-run", "--sensors", "120,120,900,120,120",
                              "--camera-calib", calib.string()});
  ASSERT_EQ(run.wait(30.0), 0) << run.err();
  const std::string out = run.out();
  EXPECT_NE(out.find("camera calibration " + calib.string() + ": fx 278.40 fy 278.40 cx 159.50 cy 119.50 px, k1 -0.20000"),
            std::string::npos) << out;
  EXPECT_NE(out.find("would command: left"), std::string::npos) << out;
  EXPECT_FALSE(rig.bench.ever_drove());
}

TEST(RunCli, HelpExplainsEveryOptionWithExamples) {
  Rig rig("help");
  ChildProcess run = rig.run({"run", "--help"});
  ASSERT_EQ(run.wait(10.0), 0);
  const std::string help = run.out();
  for (const char* o : {"--robot", "--camera", "--serial", "--baud", "--colours", "--camera-calib", "--dry-run", "--sensors", "--snapshot",
                        "--seconds", "--json", "--line", "--model", "--tackle", "Examples", "fw-sim"})
    EXPECT_NE(help.find(o), std::string::npos) << o;
}
