// `robocop run`: the mission on the real robot (docs/real_robot.md).
//
//   robocop run --robot robot.yaml --camera SRC --serial PORT [--baud B] [--colours FILE]
//               [--camera-calib camera.yaml] [--dry-run [--sensors A,B,C,D,E]] [--seconds S] [--line L]
//               [--model M] [--tackle] [--json] [--record DIR] [--view]
//   robocop run --robot robot.yaml --camera SRC --snapshot FILE      one frame to calibrate on
//
// Everything given is checked before anything moves: the robot file, the
// camera calibration file (robocop camera-calibrate: laid over the robot
// file's camera, so the mission's perception measures through its intrinsics
// and undoes its lens distortion, as vision-eval --camera-calib does; one of
// another resolution than the robot file's camera is refused), the
// colours file, the mission's settings, the camera (it opens, its first frame
// has the robot file's size) and the serial port (it exists, is free, and a
// robot firmware answers); any of them wrong exits 2 with a message naming
// it. Then the loop (run/run_loop.h) runs until the mission ends, the camera
// ends, --seconds pass or Ctrl-C / SIGTERM, and a summary is printed: frames,
// commands, shots, link retries and faults, and the capture-to-command
// latency's median and 99th percentile.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/controller_factory.h"
#include "apps/output_paths.h"
#include "apps/run_session.h"
#include "apps/sensor_option.h"
#include "common/errors.h"
#include "config/robot_file.h"
#include "control/mission_factory.h"
#include "io/camera_source.h"
#include "run/frame_feed.h"
#include "run/robot_channel.h"
#include "run/run_loop.h"
#include "vision/camera_calibration.h"
#include "vision/colours_file.h"
#include "vision/image_io.h"

namespace robocop::cli {

namespace {

struct RunArgs {
  std::string robot_file;
  std::string camera;
  std::string serial;
  int baud = 115200;
  std::string colours;
  std::string camera_calib;
  bool dry_run = false;
  std::string sensors;
  double seconds = 0.0;
  std::string snapshot;
  bool json = false;
  RunSessionOptions session;
  control::MissionSettings settings;
  bool model_given = false;
};

// A snapshot is the frame after this many: about a second at 30 Hz, for the
// camera's own controls to have settled on the settings just set.
constexpr int kSnapshotSettleFrames = 30;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

std::unique_ptr<robot::Controller> make_run_mission(const RunArgs& a, const robot::RobotDescription& robot) {
  try {
    if (a.colours.empty()) return control::make_mission_controller(robot, a.settings);
    const vision::ColourSet colours = vision::load_colours_file(a.colours);
    if (a.model_given && vision::parse_model(a.settings.model) != colours.model)
      throw InputError("--model " + a.settings.model + ": the colours file '" + a.colours + "' is for another model");
    return control::make_mission_controller(robot, a.settings, colours);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mission: ") + e.what());
  }
}

std::string setting_text(const io::CameraSetting& s) {
  char buf[256];
  if (std::isfinite(s.got)) {
    std::snprintf(buf, sizeof buf, "%s %g: %s (camera reports %g%s%s)", s.key.c_str(), s.wanted,
                  s.applied ? "applied" : "NOT applied", s.got, s.note.empty() ? "" : "; ", s.note.c_str());
  } else {
    std::snprintf(buf, sizeof buf, "%s %g: NOT applied (%s)", s.key.c_str(), s.wanted, s.note.c_str());
  }
  return buf;
}

nlohmann::json report_json(const RunArgs& a, const io::CameraSource& cam, const run::RunReport& r) {
  nlohmann::json j;
  j["end_reason"] = r.end_reason;
  j["duration_s"] = r.duration_s;
  j["frames"] = r.frames;
  j["frames_captured"] = r.frames_captured;
  j["frames_dropped"] = r.frames_dropped;
  j["camera_start_steady_s"] = r.camera_start_steady_s;
  j["last_frame_steady_s"] = r.last_frame_steady_s;
  j["steps"] = r.steps;
  j["commands"] = r.channel.commands;
  j["shots"] = r.channel.shots;
  j["link"] = {{"retries", r.channel.retries},       {"failures", r.channel.link_failures},
               {"drops", r.channel.link_drops},      {"reconnects", r.channel.reconnects},
               {"firmware_resets", r.channel.firmware_resets}, {"failsafe_seen", r.channel.failsafe_seen}};
  j["latency_ms"] = {{"median", r.latency_median_s * 1e3}, {"p99", r.latency_p99_s * 1e3},
                     {"frames", r.latencies_s.size()}};
  j["camera_stalls"] = r.camera_stalls;
  j["loop_stalls"] = r.loop_stalls;
  j["longest_stall_s"] = r.longest_stall_s;
  j["halted"] = r.halted;
  j["stop_sent"] = r.stop_sent;
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& s : cam.settings())
    settings.push_back({{"key", s.key}, {"wanted", s.wanted}, {"got", std::isfinite(s.got) ? nlohmann::json(s.got) : nlohmann::json()},
                        {"applied", s.applied}, {"note", s.note}});
  j["camera"] = {{"source", cam.source()}, {"kind", io::to_string(cam.kind())}, {"backend", cam.backend()},
                 {"fps", cam.fps()}, {"settings", settings}};
  if (a.dry_run) j["dry_run"] = true;
  else j["serial"] = {{"port", a.serial}, {"baud", a.baud}};
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events) events.push_back({{"steady_s", e.steady_s}, {"what", e.what}});
  j["events"] = events;
  return j;
}

void print_report(const run::RunReport& r) {
  const auto& c = r.channel;
  std::printf("result: %s after %.1f s\n", r.end_reason.c_str(), r.duration_s);
  std::printf("frames %llu stepped (%llu captured, %llu dropped), commands %llu, shots %llu, link retries %llu\n",
              static_cast<unsigned long long>(r.frames), static_cast<unsigned long long>(r.frames_captured),
              static_cast<unsigned long long>(r.frames_dropped), static_cast<unsigned long long>(c.commands),
              static_cast<unsigned long long>(c.shots), static_cast<unsigned long long>(c.retries));
  std::printf("faults: link drops %d (reconnected %d), firmware resets %d, camera stalls %d, loop stalls %d "
              "(longest %.0f ms)\n",
              c.link_drops, c.reconnects, c.firmware_resets, r.camera_stalls, r.loop_stalls, r.longest_stall_s * 1e3);
  std::printf("latency capture-to-command: median %.2f ms, p99 %.2f ms over %zu frames\n", r.latency_median_s * 1e3,
              r.latency_p99_s * 1e3, r.latencies_s.size());
  std::printf("%s\n", r.stop_sent ? "robot stopped; port closed" : "robot left to its failsafe (link down); port closed");
}

// `--snapshot`: one frame as the run would see it, for `robocop calibrate`.
int take_snapshot(io::CameraSource& camera, const std::string& out) {
  cv::Mat frame, last;
  for (int i = 0; i <= kSnapshotSettleFrames && camera.read(frame); ++i) frame.copyTo(last);
  if (last.empty()) throw std::runtime_error("camera '" + camera.source() + "': no frame to save (" + camera.end_reason() + ")");
  vision::save_image(last, out);
  std::printf("wrote %s (%dx%d); calibrate with: robocop calibrate %s --out colours.yaml\n", out.c_str(), last.cols,
              last.rows, out.c_str());
  return 0;
}

int run_real(const RunArgs& a) {
  if (!a.snapshot.empty()) require_writable_target(a.snapshot, "snapshot image");
  if (!a.dry_run && a.snapshot.empty() && a.serial.empty())
    throw InputError("--serial: required (or --dry-run to command nothing, or --snapshot)");
  if (!a.sensors.empty() && !a.dry_run) throw InputError("--sensors: only with --dry-run (the robot's own sensors are read)");
  RunSession::check(a.session);
  const robot::RobotDescription robot = vision::calibrated_robot(
      config::load_robot_file(a.robot_file), a.camera_calib.empty() ? std::nullopt : std::optional(a.camera_calib));
  const std::unique_ptr<robot::Controller> mission = make_run_mission(a, robot);
  io::CameraSource camera(a.camera, robot.camera);
  FILE* out = a.json ? stderr : stdout;
  std::fprintf(out, "camera: %s (%s, %s backend, %dx%d, %.1f fps%s)\n", a.camera.c_str(), io::to_string(camera.kind()),
               camera.backend().c_str(), robot.camera.width_px, robot.camera.height_px, camera.fps(),
               camera.live() ? "" : ", played at that rate");
  for (const auto& s : camera.settings()) std::fprintf(out, "  camera setting %s\n", setting_text(s).c_str());
  if (!a.camera_calib.empty())
    std::fprintf(out, "  camera calibration %s: fx %.2f fy %.2f cx %.2f cy %.2f px, k1 %.5f k2 %.5f p1 %.5f p2 %.5f k3 %.5f\n",
                 a.camera_calib.c_str(), robot.camera.fx_px, robot.camera.fy_px, robot.camera.cx_px,
                 robot.camera.cy_px, robot.camera.k1, robot.camera.k2, robot.camera.p1, robot.camera.p2, robot.camera.k3);
  if (!a.snapshot.empty()) return take_snapshot(camera, a.snapshot);
  RunSession session(*mission, robot, a.session);
  const double t0 = run::steady_s();
  run::Log log = [t0, &session](const std::string& what) {
    std::fprintf(stderr, "run: [%8.3f s] %s\n", run::steady_s() - t0, what.c_str());
    session.loop_event(what);
  };
  std::unique_ptr<run::RobotChannel> channel;
  if (a.dry_run) {
    const LineSensorReadings fixed = a.sensors.empty() ? LineSensorReadings{} : parse_sensors(a.sensors);
    channel = std::make_unique<run::DryChannel>(fixed, [out](const std::string& line) { std::fprintf(out, "%s\n", line.c_str()); });
  } else {
    channel = std::make_unique<run::LinkChannel>(a.serial, a.baud, log);
    std::fprintf(out, "robot: firmware answers on %s at %d bit/s\n", a.serial.c_str(), a.baud);
  }
  std::fflush(out);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  run::RunParams params;
  params.seconds = a.seconds;
  run::FrameFeed feed(camera);
  run::RunLoop loop(feed, *channel, *mission, params, log);
  loop.stop_when([&session]() -> std::string {
    if (g_stop != 0) return "stop requested (signal)";
    return session.quit() ? "stopped from the live view (q)" : "";
  });
  loop.on_step([&session](const run::StepRecord& s) { session.step(s); });
  const run::RunReport report = loop.run();
  channel.reset();  // closes the port
  const nlohmann::json summary = report_json(a, camera, report);
  const std::vector<std::string> written =
      session.finish(report, summary, a.camera, a.dry_run ? "dry run (no port)" : a.serial);
  if (a.json) std::printf("%s\n", summary.dump().c_str());
  else print_report(report);
  for (const std::string& w : written) std::fprintf(out, "wrote %s\n", w.c_str());
  return 0;
}

}  // namespace

void add_run_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = root.add_subcommand(
      "run",
      "Run the mission on the real robot: camera frames from SRC, commands over the serial link "
      "(docs/real_robot.md).");
  cmd->footer(
      "Everything is checked before anything moves (bad input exits 2). Examples:\n"
      "  robocop run --robot robot.yaml --camera 0 --snapshot arena.png\n"
      "      one frame with the robot file's camera settings, to calibrate on: robocop calibrate arena.png\n"
      "  robocop run --robot robot.yaml --camera 0 --serial /dev/ttyUSB0\n"
      "      webcam 0, ATmega16 on a USB adapter at 115200 bit/s\n"
      "  robocop run --robot robot.yaml --camera http://192.168.1.20:8080/video --serial /dev/ttyUSB0 \\\n"
      "              --colours arena_colours.yaml\n"
      "      a phone's camera app as the camera, colours calibrated in the arena (robocop calibrate)\n"
      "  robocop run --robot robot.yaml --camera run1.avi --dry-run --sensors 120,120,900,120,120\n"
      "      a recorded video at its own rate, the line under the centre sensor: what it would command\n"
      "  robocop fw-sim build/firmware/robocop_fw_atmega16.elf --pty --world default --robot-out robot.yaml\n"
      "  robocop run --robot robot.yaml --camera http://127.0.0.1:PORT/video.mjpg --serial /dev/pts/N\n"
      "      the whole path with no hardware: the real firmware under simavr drives the simulated robot");
  cmd->add_option("--robot", args->robot_file, "Robot description file (docs/robot.md): camera size, mount and "
                  "colour-tracking settings, wheels, sensors")->required();
  cmd->add_option("--camera", args->camera,
                  "Frame source as cv::VideoCapture opens it: a device index (0), /dev/videoN, a video file "
                  "(played at its own frame rate), an image sequence (frames/%04d.png) or a stream URL "
                  "(http://.../video.mjpg, rtsp://...)")->required();
  cmd->add_option("--serial", args->serial, "The robot's serial port, e.g. /dev/ttyUSB0 (or the pty of fw-sim)");
  cmd->add_option("--baud", args->baud, "Bit rate of the link (the robot firmware's is 115200)")->capture_default_str();
  cmd->add_option("--colours", args->colours, "Colours file from `robocop calibrate` (default: the model's built-in colours)");
  cmd->add_option("--camera-calib", args->camera_calib,
                  "Camera calibration file from `robocop camera-calibrate` (docs/camera_calibration.md), of the "
                  "robot file's camera resolution: perception measures through its intrinsics and undoes its lens "
                  "distortion (default: the pinhole from camera.hfov_deg)");
  auto* dry = cmd->add_flag("--dry-run", args->dry_run,
                            "Run perception and the mission and print what it would command; no port is opened");
  cmd->add_option("--sensors", args->sensors,
                  "With --dry-run: the five line-sensor readings the mission gets, 0..1023, e.g. 120,120,900,120,120 "
                  "(default: all 0, so the mission searches for the line and halts)")->needs(dry);
  cmd->add_option("--seconds", args->seconds, "Stop after this many seconds (default: until the mission or camera ends, or Ctrl-C)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--snapshot", args->snapshot,
                  "Save one camera frame (PNG), taken with the robot file's camera settings after about a second, "
                  "and exit: the image to calibrate colours on (robocop calibrate); no port is opened");
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object on stdout (messages on stderr)");
  cmd->add_option("--record", args->session.record_dir,
                  "Record the run into this folder: report.html (summary, odometry path, plots of line error, "
                  "wheel commands, detections and capture-to-command latency, events with their frames), "
                  "video.avi (annotated frames), ticks.jsonl, events.jsonl, result.json (docs/recording.md)");
  cmd->add_flag("--view", args->session.view,
                "Show the annotated camera frames in a window as the run goes (needs a display); keys: space "
                "pauses (the loop waits: the firmware's failsafe stops the motors, the mission resumes where it was), "
                "s saves the frame, q stops the robot and ends the run");
  const MissionOptions m = add_mission_options(*cmd, args->settings);
  cmd->add_flag("--trace", args->settings.trace, "Mission prints its decisions to stderr");
  cmd->callback([args, m, &exit_code] {
    args->model_given = m.model->count() > 0;
    exit_code = run_real(*args);
  });
}

ROBOCOP_COMMAND(add_run_command);

}  // namespace robocop::cli
