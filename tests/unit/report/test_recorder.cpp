// The recorder without any simulator: synthetic frames and events in, a
// whole record folder out (logs, video, thumbnails, contact sheet, report);
// an abandoned recording leaves no temporary file; bad folders are bad input;
// the annotated frame shows the targets, the aim and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/errors.h"
#include "report/frame_annotator.h"
#include "report/recorder.h"

namespace robocop::report {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("robocop_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::vector<std::string> tmp_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  return out;
}

std::vector<nlohmann::json> read_lines(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// A dark 320x240 frame with a red criminal box, and vision's target for it.
cv::Mat frame_with_criminal(int i, vision::Target& t) {
  cv::Mat f(240, 320, CV_8UC3, cv::Scalar(20, 20, 20));
  cv::rectangle(f, cv::Rect(100 + i, 80, 30, 70), cv::Scalar(30, 30, 200), cv::FILLED);
  t = {};
  t.kind = vision::ColourClass::Criminal;
  t.number = 1;
  t.x = 100 + i, t.y = 80, t.w = 30, t.h = 70;
  t.cx = t.x + 15.0, t.cy = 115.0;
  t.distance_m = 0.84;
  t.confidence = 0.9;
  return f;
}

TEST(Recorder, WritesAWholeFolder) {
  const fs::path dir = fresh_dir("whole");
  {
    Recorder rec(RecorderOptions{dir.string(), 30.0, 10, true});
    for (int i = 0; i < 40; ++i) {
      vision::Target t;
      const cv::Mat raw = frame_with_criminal(i, t);
      FrameOverlay o;
      o.targets = {t};
      o.state = "aim";
      rec.frame(i / 30.0, raw, annotate_frame(raw, o));
      rec.tick("{\"tick\":" + std::to_string(i) + "}");
      if (i == 5) rec.event({i / 30.0, "fire", "fires at track 0", {{"track", 0}}, true, -1, ""});
      if (i == 5) rec.event({i / 30.0, "hit", "shot 0 hit criminal 2", nlohmann::json::object(), true, -1, ""});
      if (i == 7) rec.event({i / 30.0, kStateEvent, "state verify", {{"state", "verify"}}, false, -1, ""});
    }
    EXPECT_FALSE(tmp_files(dir).empty());  // the logs and the video grow under temporary names
    rec.image("map.png", cv::Mat(50, 80, CV_8UC3, cv::Scalar(1, 2, 3)));
    const auto written = rec.finish({});
    EXPECT_FALSE(written.empty());
  }
  EXPECT_TRUE(tmp_files(dir).empty());
  for (const char* f : {"ticks.jsonl", "events.jsonl", "video.avi", "contact_sheet.png", "map.png", "report.html"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_EQ(read_lines(dir / "ticks.jsonl").size(), 40u);
  const auto ev = read_lines(dir / "events.jsonl");
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_EQ(ev[0]["kind"], "fire");
  EXPECT_EQ(ev[0]["track"], 0);
  EXPECT_EQ(ev[0]["frame"], 5);
  EXPECT_EQ(ev[0]["thumb"], "thumbs/000005.jpg");
  EXPECT_EQ(ev[1]["thumb"], ev[0]["thumb"]);  // one frame, one thumbnail
  EXPECT_FALSE(ev[2].contains("thumb"));
  const cv::Mat thumb = cv::imread((dir / "thumbs/000005.jpg").string());
  ASSERT_FALSE(thumb.empty());
  EXPECT_EQ(thumb.cols, kThumbWidth_px);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "frames"), fs::directory_iterator{}), 4);  // 0, 10, 20, 30
  cv::VideoCapture video((dir / "video.avi").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 40);
  cv::Mat first;
  ASSERT_TRUE(video.read(first));
  EXPECT_EQ(first.cols, 640);
  EXPECT_EQ(first.rows, 480 + kAnnotatePanel_px);
  std::ifstream html(dir / "report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("thumbs/000005.jpg"), std::string::npos);
  EXPECT_NE(page.find("contact_sheet.png"), std::string::npos);
  EXPECT_NE(page.find("href=\"video.avi\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(Recorder, AnAbandonedRecordingLeavesNoTemporaryFile) {
  const fs::path dir = fresh_dir("abandoned");
  {
    Recorder rec(RecorderOptions{dir.string(), 30.0, 0, true});
    vision::Target t;
    const cv::Mat raw = frame_with_criminal(0, t);
    rec.frame(0, raw, annotate_frame(raw, {}));
    rec.tick("{}");
    rec.event({0, "fault", "camera frames stopped arriving", nlohmann::json::object(), true, -1, ""});
  }  // destroyed without finish(): the run threw, or was interrupted
  EXPECT_TRUE(tmp_files(dir).empty());
  EXPECT_FALSE(fs::exists(dir / "ticks.jsonl"));
  EXPECT_FALSE(fs::exists(dir / "video.avi"));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
  fs::remove_all(dir);
}

TEST(RecordFolder, BadFoldersAreInputErrors) {
  const fs::path dir = fresh_dir("bad");
  fs::create_directories(dir);
  const fs::path file = dir / "a_file";
  std::ofstream(file) << "x";
  try {
    check_record_folder(file.string(), "--record");
    FAIL() << "a file was accepted as a record folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a file, expected a folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_record_folder((file / "below").string(), "--record"), InputError);
  EXPECT_THROW(check_record_folder("/proc/robocop-record", "--record"), InputError);
  EXPECT_NO_THROW(check_record_folder((dir / "new" / "deeper").string(), "--record"));
  EXPECT_TRUE(fs::is_directory(dir / "new" / "deeper"));
  EXPECT_TRUE(fs::is_empty(dir / "new" / "deeper"));  // the write probe is gone
  fs::remove_all(dir);
}

TEST(FrameAnnotator, TargetsAimAndLineWhereTheyAre) {
  vision::Target t;
  const cv::Mat raw = frame_with_criminal(0, t);
  FrameOverlay o;
  o.targets = {t};
  o.aimed = 0;
  o.line_mask = cv::Mat::zeros(raw.size(), CV_8UC1);
  o.line_mask(cv::Rect(150, 200, 20, 40)).setTo(255);
  o.state = "aim";
  o.has_line_error = true;
  o.line_seen = true;
  o.line_error = 3.0;
  o.line_full_scale = 30.0;
  o.line_error_unit = "mm";
  o.status = "t 1.0 s  score 0";
  const cv::Mat a = annotate_frame(raw, o);
  ASSERT_EQ(a.size(), cv::Size(640, 480 + kAnnotatePanel_px));
  EXPECT_EQ(annotate_scale(320), 2);
  EXPECT_EQ(annotate_scale(640), 1);
  // The criminal's box (vision's red, 2 px outside the target) at twice the coordinates.
  const cv::Vec3b box = a.at<cv::Vec3b>(80 * 2 - 2, 115 * 2);
  EXPECT_EQ(box, cv::Vec3b(60, 60, 255));
  // The aim point: the centre column at the target's centre row, yellow.
  const cv::Vec3b aim = a.at<cv::Vec3b>(115 * 2 + 5, 320);
  EXPECT_GT(aim[1], 150);
  EXPECT_GT(aim[2], 200);
  EXPECT_LT(aim[0], 80);
  // The line's pixels tinted cyan: blue and green well above red.
  const cv::Vec3b line = a.at<cv::Vec3b>(220 * 2, 160 * 2 + 5);
  EXPECT_GT(line[0], line[2] + 60);
  EXPECT_GT(line[1], line[2] + 60);
  // The panel is drawn (not the frame's dark floor).
  EXPECT_EQ(a.at<cv::Vec3b>(480 + 2, 600), cv::Vec3b(32, 28, 24));
  EXPECT_EQ(raw.at<cv::Vec3b>(200, 150), cv::Vec3b(20, 20, 20));  // the input is untouched
}

}  // namespace
}  // namespace robocop::report
