// `robocop sim --record` and `eval --record-worst` end to end, on a one-room
// arena (about 22 s simulated): the run is the same with and without the
// recording; the folder holds every file, whole, that the report names; the
// report renders in headless Chromium without a console error, every image
// loads and the plots are drawn; an interrupted run leaves whole files; bad
// folders, K and a missing display are refused before the run.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli_helpers.h"
#include "common/cli_run.h"

namespace robocop::testing {
namespace {

const std::string kExe = ROBOCOP_EXE;
const std::string kArena = std::string(ROBOCOP_TEST_DATA) + "/report/one_room.yaml";

// The --json object without what differs run to run or names the folder.
nlohmann::json stable(const std::string& out) {
  nlohmann::json j = nlohmann::json::parse(out);
  j.erase("wall_time_s");
  j.erase("record_dir");
  return j;
}

// One recording shared by the tests below (made once: it is the slow part).
const fs::path& recorded() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("record") / "run";
    const CliRun r = run_cli(kExe, "sim --arena '" + kArena + "' --record '" + d.string() + "' --frame-every 100");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return d;
  }();
  return dir;
}

std::vector<std::string> img_sources(const std::string& html) { return quoted_after(html, "<img src=\""); }

TEST(SimRecord, TheRunIsTheSameWithAndWithoutARecording) {
  const CliRun plain = run_cli(kExe, "sim --arena '" + kArena + "' --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const fs::path dir = fresh_dir("record_json") / "run";
  const CliRun rec = run_cli(kExe, "sim --arena '" + kArena + "' --json --no-video --frame-every 0 --record '" +
                                       dir.string() + "'");
  ASSERT_EQ(rec.exit_code, 0) << rec.output;
  EXPECT_EQ(stable(plain.output), stable(rec.output));
  nlohmann::json saved = nlohmann::json::parse(read_text(dir / "result.json"));
  const nlohmann::json printed = stable(rec.output);
  for (const char* k : {"score", "criminals_neutralised", "end_reason", "sim_time_s", "ticks", "targets"})
    EXPECT_EQ(saved[k], printed[k]) << k;
}

TEST(SimRecord, TheFolderHoldsEveryFileWhole) {
  const fs::path& dir = recorded();
  EXPECT_TRUE(tmp_files(dir).empty());
  const nlohmann::json result = nlohmann::json::parse(read_text(dir / "result.json"));
  EXPECT_EQ(result["end_reason"], "finished");
  // One tick line per tick, with the mission's state and the controller's step time.
  const auto ticks = read_json_lines(dir / "ticks.jsonl");
  ASSERT_EQ(static_cast<long long>(ticks.size()), result["ticks"].get<long long>());
  int steered = 0;
  for (const auto& t : ticks) {
    ASSERT_TRUE(t.contains("state") && t.contains("step_ms") && t.contains("cmd_l")) << t.dump();
    steered += t.contains("line_error");
  }
  EXPECT_GT(steered, 100);
  // Events in time order: the mission's decisions and the simulator's truth.
  const auto events = read_json_lines(dir / "events.jsonl");
  std::multiset<std::string> kinds;
  double last_t = -1;
  for (const auto& e : events) {
    kinds.insert(e["kind"].get<std::string>());
    EXPECT_GE(e["t"].get<double>(), last_t);
    last_t = e["t"];
    if (e.contains("thumb")) {
      const cv::Mat thumb = cv::imread((dir / e["thumb"].get<std::string>()).string());
      EXPECT_FALSE(thumb.empty()) << e.dump();
    }
  }
  EXPECT_EQ(events.front()["kind"], "state");
  EXPECT_EQ(events.front()["state"], "start");
  EXPECT_EQ(kinds.count("fire"), result["shots_fired"].get<size_t>());
  EXPECT_EQ(kinds.count("hit"), result["criminals_neutralised"].get<size_t>());
  EXPECT_EQ(kinds.count("door"), 1u);
  EXPECT_EQ(events.back()["kind"], "end");
  EXPECT_EQ(events.back()["text"], "finished");
  // The video: every camera frame, annotated at twice the camera's 320x240.
  cv::VideoCapture video((dir / "video.avi").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(static_cast<long long>(video.get(cv::CAP_PROP_FRAME_COUNT)), result["frames"].get<long long>());
  cv::Mat frame;
  ASSERT_TRUE(video.read(frame));
  EXPECT_EQ(frame.size(), cv::Size(640, 480 + 64));
  for (const char* f : {"map.png", "contact_sheet.png", "frames/000000.png", "frames/000100.png"})
    EXPECT_FALSE(cv::imread((dir / f).string()).empty()) << f;
}

TEST(SimRecord, TheReportNamesOnlyFilesThatExistAndNothingOutside) {
  const fs::path& dir = recorded();
  const std::string html = read_text(dir / "report.html");
  const auto images = img_sources(html);
  EXPECT_GE(images.size(), 4u);  // the map, the contact sheet, thumbnails
  for (const std::string& src : images) EXPECT_FALSE(cv::imread((dir / src).string()).empty()) << src;
  for (const char* id : {"plot-timeline", "plot-line-error", "plot-wheels", "plot-detections", "plot-latency"})
    EXPECT_NE(html.find(std::string("<svg id=\"") + id + "\""), std::string::npos) << id;
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  for (const std::string& link : quoted_after(html, "href=\"")) EXPECT_TRUE(fs::exists(dir / link)) << link;
}

TEST(SimRecord, TheReportRendersInHeadlessChromium) {
  if (!on_path("chromium")) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path& dir = recorded();
  // As it is: no console message at all (the page has no script), the plots in the DOM.
  const std::string dom = chromium("--dump-dom", dir / "report.html");
  EXPECT_EQ(dom.find("CONSOLE"), std::string::npos) << dom.substr(0, 2000);
  EXPECT_NE(dom.find("<svg id=\"plot-wheels\""), std::string::npos);
  EXPECT_NE(dom.find("<polyline class=\"series\""), std::string::npos);
  // A copy with a probe that asks the browser which images did not load.
  std::string probe = read_text(dir / "report.html");
  probe.insert(probe.rfind("</body>"),
               "<script>window.addEventListener('load',()=>{const bad=[...document.images].filter("
               "i=>!i.complete||i.naturalWidth==0).map(i=>i.getAttribute('src'));document.body.setAttribute("
               "'data-broken',bad.length?bad.join(' '):'none');document.body.setAttribute('data-images',"
               "document.images.length);});</script>");
  std::ofstream(dir / "probe.html") << probe;
  const std::string probed = chromium("--dump-dom", dir / "probe.html");
  fs::remove(dir / "probe.html");
  EXPECT_NE(probed.find("data-broken=\"none\""), std::string::npos) << probed.substr(0, 600);
  EXPECT_NE(probed.find("data-images=\"" + std::to_string(img_sources(read_text(dir / "report.html")).size()) + "\""),
            std::string::npos);
  // The screenshot shows the plots: their series' colours, in lines of many pixels.
  const fs::path shot = dir.parent_path() / "report.png";
  chromium("--screenshot='" + shot.string() + "' --window-size=1200,2600", dir / "report.html");
  const cv::Mat img = cv::imread(shot.string());
  ASSERT_FALSE(img.empty()) << "no screenshot";
  EXPECT_GT(pixels_near(img, 0x1f77b4, 30), 300) << "left wheel (blue) not drawn";
  EXPECT_GT(pixels_near(img, 0xff7f0e, 30), 300) << "right wheel (orange) not drawn";
  EXPECT_GT(pixels_near(img, 0x9467bd, 30), 300) << "latency (purple) not drawn";
  EXPECT_GT(pixels_near(img, 0x2ca02c, 30), 100) << "hostages (green) not drawn";
}

TEST(SimRecord, AnInterruptedRunLeavesOnlyWholeFiles) {
  const fs::path dir = fresh_dir("interrupted") / "run";
  // The default arena: about 100 s simulated, stopped after a second of it.
  Background sim({kExe, "sim", "--record", dir.string(), "--frame-every", "0"}, dir.parent_path() / "out.txt");
  ASSERT_TRUE(sim.started());
  ASSERT_TRUE(wait_for([&] { return fs::exists(dir / "thumbs/000030.jpg") || fs::exists(dir / "video.tmp.avi"); },
                       std::chrono::seconds(60)));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  sim.signal(SIGINT);
  EXPECT_EQ(sim.wait(std::chrono::seconds(120)), 128 + SIGINT) << read_text(dir.parent_path() / "out.txt");
  EXPECT_TRUE(tmp_files(dir).empty());
  const nlohmann::json result = nlohmann::json::parse(read_text(dir / "result.json"));
  EXPECT_EQ(result["end_reason"], "controller halted: interrupted (signal 2)");
  EXPECT_EQ(read_json_lines(dir / "events.jsonl").back()["kind"], "stop");
  EXPECT_TRUE(fs::is_regular_file(dir / "report.html"));
  EXPECT_TRUE(fs::is_regular_file(dir / "video.avi"));
}

TEST(SimRecord, BadInputIsRefusedBeforeTheRun) {
  const fs::path dir = fresh_dir("bad");
  std::ofstream(dir / "a_file") << "x";
  CliRun r = run_cli(kExe, "sim --record '" + (dir / "a_file").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("is a file, expected a folder"), std::string::npos) << r.output;
  r = run_cli(kExe, "sim --record '" + (dir / "a_file" / "below").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run_cli("/usr/bin/env", "-u DISPLAY -u QT_QPA_PLATFORM '" + kExe + "' sim --view");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--view: no display ($DISPLAY is not set)"), std::string::npos) << r.output;
  const std::string sweep = "eval --arenas 2 --rooms 1 --seed 1 --progress off --record '" + (dir / "w").string() + "'";
  for (const char* k : {" --record-worst 0", " --record-worst 3", ""}) {
    r = run_cli(kExe, sweep + k);
    EXPECT_EQ(r.exit_code, 2) << k << ": " << r.output;
    EXPECT_EQ(r.output.find("\"runs\""), std::string::npos) << "the sweep ran";
  }
  EXPECT_NE(run_cli(kExe, sweep + " --record-worst 3").output.find("expected 1..2"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "w"));
}

TEST(EvalRecordWorst, RecordsTheWorstRunsWithTheirReports) {
  const fs::path dir = fresh_dir("worst");
  const std::string sweep = "eval --arenas 2 --rooms 1 --seed 1 --json --progress off";
  int plain_exit = -1, rec_exit = -1;
  const std::string plain = stdout_of("'" + kExe + "' " + sweep, &plain_exit);
  ASSERT_EQ(plain_exit, 0) << plain;
  const std::string rec = stdout_of("'" + kExe + "' " + sweep + " --record '" + dir.string() + "' --record-worst 1",
                                    &rec_exit);
  ASSERT_EQ(rec_exit, 0) << rec;
  EXPECT_EQ(plain, rec);  // stdout: the sweep's JSON, unchanged
  const nlohmann::json runs = nlohmann::json::parse(plain)["runs"];
  std::vector<std::pair<int, int>> by_score;  // (score, index)
  for (const auto& r : runs) by_score.emplace_back(r["score"].get<int>(), r["index"].get<int>());
  std::sort(by_score.begin(), by_score.end());
  const std::string index = read_text(dir / "index.html");
  for (int k = 0; k < 2; ++k) {
    const fs::path run = dir / ("run-" + std::to_string(by_score[static_cast<size_t>(k)].second));
    if (k < 1) {
      EXPECT_TRUE(fs::is_regular_file(run / "report.html")) << run;
      const nlohmann::json result = nlohmann::json::parse(read_text(run / "result.json"));
      EXPECT_EQ(result["score"].get<int>(), by_score[static_cast<size_t>(k)].first);
      EXPECT_NE(index.find(run.filename().string() + "/report.html"), std::string::npos);
      EXPECT_TRUE(tmp_files(run).empty());
    } else {
      EXPECT_FALSE(fs::exists(run)) << "recorded a run that is not among the worst";
    }
  }
}

}  // namespace
}  // namespace robocop::testing
