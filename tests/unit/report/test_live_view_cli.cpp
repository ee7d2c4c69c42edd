// `robocop sim --view` for real: an X server of its own (Xvfb), the window
// found and driven with xdotool, the screen taken with ImageMagick's import.
// Space pauses (two saves a second apart save the same frame), space again
// resumes (the next save is a later frame), s saves the frame shown, q ends
// the run with the robot stopped and the recording whole; the screenshot
// shows the frame the view saved, at the window's origin, 1:1.
#include <gtest/gtest.h>

#include <string>

#include <opencv2/imgcodecs.hpp>

#include "cli_helpers.h"
#include "common/cli_run.h"
#include "common/test_media.h"

namespace robocop::testing {
namespace {

const std::string kExe = ROBOCOP_EXE;
const std::string kArena = std::string(ROBOCOP_TEST_DATA) + "/report/one_room.yaml";
constexpr int kPanel_px = 64;  // report::kAnnotatePanel_px

// An Xvfb display of its own, stopped when destroyed.
class VirtualDisplay {
public:
  explicit VirtualDisplay(const fs::path& log) {
    for (int n = 100 + ::getpid() % 300, tries = 0; tries < 20; ++n, ++tries) {
      if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n))) continue;
      name_ = std::string(1, ':').append(std::to_string(n));
      server_ = std::make_unique<Background>(
          std::vector<std::string>{"Xvfb", name_, "-screen", "0", "800x600x24", "-nolisten", "tcp"}, log);
      if (wait_for([&] { return fs::exists("/tmp/.X11-unix/X" + std::to_string(n)); }, std::chrono::seconds(10))) return;
      server_.reset();
    }
    name_.clear();
  }
  const std::string& name() const { return name_; }

private:
  std::string name_;
  std::unique_ptr<Background> server_;
};

// The first of the tools the GUI tests drive the window with that is missing ("" : none).
std::string missing_gui_tool() {
  for (const char* tool : {"Xvfb", "xdotool", "import"})
    if (!on_path(tool)) return tool;
  return "";
}

// This process and the robocop it starts show their windows on `display`.
// Under ASan: Qt's own leak at exit is not ours (lsan_gui.supp); the process must still exit 0.
void use_display(const VirtualDisplay& display) {
  ::setenv("DISPLAY", display.name().c_str(), 1);
  ::setenv("QT_QPA_PLATFORM", "xcb", 1);
  ::setenv("LSAN_OPTIONS", ("suppressions=" + std::string(ROBOCOP_SOURCE_DIR) + "/tests/unit/report/lsan_gui.supp").c_str(),
           0);
}

std::vector<fs::path> saved_views(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("view-", 0) == 0) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

double mean_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(LiveView, SpaceSAndQUnderXvfb) {
  if (const std::string missing = missing_gui_tool(); !missing.empty())
    GTEST_SKIP() << missing << " is not installed (scripts/install-deps.sh installs it)";
  const fs::path work = fresh_dir("live_view");
  const VirtualDisplay display(work / "xvfb.log");
  ASSERT_FALSE(display.name().empty()) << read_text(work / "xvfb.log");
  use_display(display);
  const fs::path dir = work / "run";
  Background sim({kExe, "sim", "--arena", kArena, "--view", "--record", dir.string(), "--no-video", "--frame-every",
                  "0"},
                 work / "out.txt");
  const std::string wid = shell("timeout 60 xdotool search --sync --name 'robocop sim' | head -1");
  ASSERT_FALSE(wid.empty()) << read_text(work / "out.txt");
  const std::string key = "xdotool key --window " + wid.substr(0, wid.find('\n')) + " ";
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // real-time pace: frames keep coming
  shell(key + "space");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  shell(key + "s");
  ASSERT_TRUE(wait_for([&] { return saved_views(dir).size() == 1; }, std::chrono::seconds(10)));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  shell(key + "s");  // still paused: the same frame, the same name
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(saved_views(dir).size(), 1u);
  const fs::path shot = work / "screen.png";
  shell("import -window root '" + shot.string() + "'");
  shell(key + "space");
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  shell(key + "s");
  EXPECT_TRUE(wait_for([&] { return saved_views(dir).size() == 2; }, std::chrono::seconds(10)));
  shell(key + "q");
  EXPECT_EQ(sim.wait(std::chrono::seconds(60)), 0) << read_text(work / "out.txt");

  const cv::Mat saved = cv::imread(saved_views(dir).front().string());
  ASSERT_EQ(saved.size(), cv::Size(640, 480 + kPanel_px));
  EXPECT_EQ(saved.at<cv::Vec3b>(480 + 2, 600), cv::Vec3b(32, 28, 24));  // the panel under the frame
  EXPECT_GT(pixels_near(saved(cv::Rect(0, 480, 200, kPanel_px)), 0xffe600, 40), 30);  // the state, in yellow
  // The screen shows that frame at the window's origin, 1:1 (below the "paused" banner at its top).
  const cv::Mat screen = cv::imread(shot.string());
  ASSERT_FALSE(screen.empty());
  const cv::Rect below_banner(0, 60, 640, 480 + kPanel_px - 60);
  EXPECT_LT(mean_abs_diff(screen(below_banner), saved(below_banner)), 2.0);
  EXPECT_GT(pixels_near(screen(cv::Rect(0, 0, 640, 40)), 0xffe600, 40), 50) << "no paused banner";
  EXPECT_EQ(screen.at<cv::Vec3b>(590, 790), cv::Vec3b(0, 0, 0)) << "the window is not at the origin, 1:1";

  // q stopped the robot and ended the run; the recording is whole.
  const nlohmann::json result = nlohmann::json::parse(read_text(dir / "result.json"));
  EXPECT_EQ(result["end_reason"], "controller halted: stopped from the live view (q)");
  EXPECT_LT(result["sim_time_s"].get<double>(), 20.0);
  EXPECT_TRUE(tmp_files(dir).empty());
  EXPECT_TRUE(fs::is_regular_file(dir / "report.html"));
  const auto ticks = read_json_lines(dir / "ticks.jsonl");
  ASSERT_FALSE(ticks.empty());
  EXPECT_EQ(ticks.back()["cmd_l"], 0.0);
  EXPECT_EQ(ticks.back()["cmd_r"], 0.0);
  EXPECT_TRUE(ticks.back().contains("halt"));
}

// `robocop run --view` on a video, dry: the window shows the annotated
// frame at the origin, and q ends the run with the robot stopped.
TEST(LiveView, RunViewQuitsOnQUnderXvfb) {
  if (const std::string missing = missing_gui_tool(); !missing.empty())
    GTEST_SKIP() << missing << " is not installed (scripts/install-deps.sh installs it)";
  const fs::path work = fresh_dir("run_view");
  const VirtualDisplay display(work / "xvfb.log");
  ASSERT_FALSE(display.name().empty()) << read_text(work / "xvfb.log");
  use_display(display);
  write_test_video(work / "camera.avi", 600, 0, 30.0);  // 20 s: q comes first
  ASSERT_EQ(run_cli(kExe, "robot --default --out '" + (work / "robot.yaml").string() + "'").exit_code, 0);
  Background run({kExe, "run", "--robot", (work / "robot.yaml").string(), "--camera", (work / "camera.avi").string(),
                  "--dry-run", "--sensors", "120,120,900,120,120", "--view", "--json"},
                 work / "out.txt");
  const std::string wid = shell("timeout 60 xdotool search --sync --name 'robocop run' | head -1");
  ASSERT_FALSE(wid.empty()) << read_text(work / "out.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const fs::path shot = work / "screen.png";
  shell("import -window root '" + shot.string() + "'");
  shell("xdotool key --window " + wid.substr(0, wid.find('\n')) + " q");
  EXPECT_EQ(run.wait(std::chrono::seconds(30)), 0) << read_text(work / "out.txt");
  const std::string out = read_text(work / "out.txt");
  EXPECT_NE(out.find("\"end_reason\":\"stopped from the live view (q)\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"stop_sent\":true"), std::string::npos) << out;
  const cv::Mat screen = cv::imread(shot.string());
  ASSERT_FALSE(screen.empty());
  EXPECT_EQ(screen.at<cv::Vec3b>(480 + 2, 600), cv::Vec3b(32, 28, 24)) << "the annotated frame's panel under the frame";
  EXPECT_GT(pixels_near(screen(cv::Rect(0, 480, 200, kPanel_px)), 0xffe600, 40), 30) << "the state, in yellow";
}

}  // namespace
}  // namespace robocop::testing
