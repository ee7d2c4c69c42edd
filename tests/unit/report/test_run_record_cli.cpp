// `robocop run --record` end to end, with no hardware: the frames a simulated
// run saw (`sim --record --frame-every 1`, an image sequence) played to
// `run --dry-run` as its camera, with the line under the centre sensor. The
// folder holds every file whole; one tick line per step and one video frame
// per frame stepped; the loop's end is in the event log; report.html renders
// in headless Chromium with every image loaded and no console message. Bad
// folders and --view without a display are refused before the camera opens.
#include <gtest/gtest.h>

#include <string>

#include <opencv2/videoio.hpp>

#include "cli_helpers.h"
#include "common/cli_run.h"

namespace robocop::testing {
namespace {

const std::string kExe = ROBOCOP_EXE;
const std::string kArena = std::string(ROBOCOP_TEST_DATA) + "/report/one_room.yaml";
const std::string kOnLine = "120,120,900,120,120";

// The recorded frames of a short simulated run, and the robot file that saw them.
const fs::path& camera_frames() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("run_record_frames");
    CliRun r = run_cli(kExe, "robot --default --out '" + (d / "robot.yaml").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_cli(kExe, "sim --arena '" + kArena + "' --no-video --frame-every 1 --record '" + (d / "sim").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

std::string run_args(const fs::path& out) {
  const fs::path& d = camera_frames();
  return "run --robot '" + (d / "robot.yaml").string() + "' --camera '" + (d / "sim/frames/%06d.png").string() +
         "' --dry-run --sensors " + kOnLine + " --seconds 4 --json --record '" + out.string() + "'";
}

TEST(RunRecord, DryRunOnRecordedFramesWritesAWholeFolderAndAReport) {
  const fs::path out = fresh_dir("run_record") / "run";
  int code = -1;
  const std::string stdout_text = stdout_of("'" + kExe + "' " + run_args(out) + " 2>/dev/null", &code);
  ASSERT_EQ(code, 0) << stdout_text;
  const nlohmann::json j = nlohmann::json::parse(stdout_text.substr(stdout_text.rfind("\n{") + 1));
  const int frames = j["frames"].get<int>(), steps = j["steps"].get<int>();
  ASSERT_GT(frames, 30) << "premise: four seconds of a 30 Hz camera";
  for (const char* f : {"report.html", "video.avi", "ticks.jsonl", "events.jsonl", "result.json", "odometry.png",
                        "contact_sheet.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  EXPECT_TRUE(tmp_files(out).empty());
  const auto ticks = read_json_lines(out / "ticks.jsonl");
  EXPECT_EQ(static_cast<int>(ticks.size()), steps) << "one tick line per step";
  ASSERT_FALSE(ticks.empty());
  for (const char* key : {"t", "left", "right", "fire", "sensors", "state", "odometry"})
    EXPECT_TRUE(ticks.front().contains(key)) << key;
  EXPECT_EQ(ticks.front()["sensors"][2], 900);
  cv::VideoCapture video((out / "video.avi").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT)), frames) << "one video frame per frame stepped";
  const auto events = read_json_lines(out / "events.jsonl");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front()["kind"], "state") << "the mission's first state";
  bool ended = false;
  for (const auto& e : events) ended |= e["kind"] == "end" && e["text"] == "run ends: --seconds reached";
  EXPECT_TRUE(ended) << "the loop's end is logged";
  EXPECT_EQ(nlohmann::json::parse(read_text(out / "result.json"))["end_reason"], j["end_reason"]);
  const std::string html = read_text(out / "report.html");
  EXPECT_NE(html.find("capture to command"), std::string::npos);
  EXPECT_NE(html.find("odometry.png"), std::string::npos);
  if (!on_path("chromium")) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  std::string probe = html;
  probe.insert(probe.rfind("</body>"),
               "<script>window.addEventListener('load',()=>{const bad=[...document.images].filter("
               "i=>!i.complete||i.naturalWidth==0).length;document.body.setAttribute('data-broken',bad);});</script>");
  std::ofstream(out / "probe.html") << probe;
  const std::string dom = chromium("--dump-dom", out / "probe.html");
  fs::remove(out / "probe.html");
  EXPECT_NE(dom.find("data-broken=\"0\""), std::string::npos) << dom.substr(0, 600);
  EXPECT_EQ(chromium("--dump-dom", out / "report.html").find("CONSOLE"), std::string::npos);
}

TEST(RunRecord, BadFoldersAndViewWithoutADisplayAreRefusedBeforeTheCamera) {
  const fs::path dir = fresh_dir("run_record_bad");
  std::ofstream(dir / "a_file") << "x";
  const std::string no_camera = "run --robot '" + (camera_frames() / "robot.yaml").string() +
                                "' --camera /nonexistent.avi --dry-run";
  CliRun r = run_cli(kExe, no_camera + " --record '" + (dir / "a_file").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--record"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("camera"), std::string::npos) << "refused before the camera: " << r.output;
  r = run_cli("/usr/bin/env", "-u DISPLAY -u QT_QPA_PLATFORM '" + kExe + "' " + no_camera + " --view");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--view: no display"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace robocop::testing
