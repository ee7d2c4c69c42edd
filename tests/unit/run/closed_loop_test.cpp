// The whole hardware path with no hardware, closed loop, on the built-in
// default arena: `robocop fw-sim ELF --pty --world default` (the real
// firmware under simavr driving the simulated robot, its camera served as
// MJPEG over HTTP) in the background, `robocop run` reading that camera with
// cv::VideoCapture and driving over the pty in the foreground, in wall-clock
// time (about the mission's simulated time: 2-3 minutes). It must do as well
// as `robocop sim --firmware` on the same arena, measured here first: every
// room, no hostage harmed, at least as many criminals down; and run must
// report its capture-to-command latency. ctest label "slow", and RUN_SERIAL:
// both processes run in real time, and a machine busy with other tests
// starves them (a camera silent for 0.5 s halts the mission, by design).
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../../common/child_process.h"

namespace {

namespace fs = std::filesystem;
using robocop::testing::ChildProcess;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

nlohmann::json json_or_fail(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception&) {
    ADD_FAILURE() << what << " is not JSON:\n" << text;
    return nlohmann::json::object();
  }
}

// The mission's longest run here (the arena's time limit is 300 s) plus start-up, with room to spare.
constexpr double kRunTimeout_s = 420.0;
// After run has ended, the world has at most this long to print its score.
constexpr double kWorldAfterRun_s = 30.0;

}  // namespace

TEST(ClosedLoop, DefaultArenaThroughFirmwarePtyAndMjpegStreamMatchesSimFirmware) {
  const fs::path dir = fs::temp_directory_path() / ("robocop_closed_loop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto p = [&](const char* name) { return (dir / name).string(); };

  ChildProcess sim(ROBOCOP_EXE, {"sim", "--firmware", ROBOCOP_FW_ELF, "--json"}, p("sim.json"), p("sim.err"));
  ASSERT_EQ(sim.wait(kRunTimeout_s), 0) << sim.err();
  const auto reference = json_or_fail(sim.out(), "sim --firmware");

  ChildProcess world(ROBOCOP_EXE, {"fw-sim", ROBOCOP_FW_ELF, "--pty", "--world", "default", "--camera-stream", "0",
                                   "--robot-out", p("robot.yaml"), "--json"},
                     p("fw.out"), p("fw.err"));
  std::vector<std::string> head;
  for (int i = 0; i < 300 && head.size() < 2; ++i) {  // its first two lines: the pty, the URL
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    head = lines_of(world.out());
  }
  ASSERT_GE(head.size(), 2u) << world.err();
  const std::string pty = head[0], url = head[1];
  ASSERT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << url;

  const auto t0 = std::chrono::steady_clock::now();
  ChildProcess run(ROBOCOP_EXE, {"run", "--robot", p("robot.yaml"), "--camera", url, "--serial", pty, "--json"},
                   p("run.json"), p("run.err"));
  const int run_exit = run.wait(kRunTimeout_s);
  // The world ends when the robot has left the last room; if run ended
  // first (a fault), stop the world to read its score.
  int world_exit = world.wait(kWorldAfterRun_s);
  if (world_exit != 0) {
    world.signal(SIGTERM);
    world_exit = world.wait(kWorldAfterRun_s);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(run_exit, 0) << run.err();
  ASSERT_EQ(world_exit, 0) << world.err();
  const auto r = json_or_fail(run.out(), "run");
  const auto out = lines_of(world.out());
  ASSERT_GE(out.size(), 3u) << world.out();
  const auto w = json_or_fail(out[2], "fw-sim");
  if (r.contains("events"))
    for (const auto& e : r["events"]) std::printf("run event: %s\n", e.value("what", "").c_str());

  std::printf("sim --firmware: %s in %.1f s, criminals %d/%d, hostages harmed %d, rooms %d/%d, score %d\n",
              reference.value("end_reason", "?").c_str(), reference.value("sim_time_s", 0.0),
              reference.value("criminals_neutralised", -1), reference.value("criminals_total", -1),
              reference.value("hostages_harmed", -1), reference.value("rooms_completed", -1),
              reference.value("rooms_total", -1), reference.value("score", 0));
  std::printf("closed loop:    %s in %.1f s (%.1f s wall), criminals %d/%d, hostages harmed %d, rooms %d/%d, score %d\n",
              w.value("end_reason", "?").c_str(), w.value("sim_time_s", 0.0), wall, w.value("criminals_neutralised", -1),
              w.value("criminals_total", -1), w.value("hostages_harmed", -1), w.value("rooms_completed", -1),
              w.value("rooms_total", -1), w.value("score", 0));
  std::printf("run: %s; frames %d, commands %d, shots %d, link retries %d; capture-to-command latency median %.2f ms, "
              "p99 %.2f ms\n",
              r.value("end_reason", "?").c_str(), r.value("frames", 0), r.value("commands", 0), r.value("shots", 0),
              r["link"].value("retries", 0), r["latency_ms"].value("median", 0.0), r["latency_ms"].value("p99", 0.0));
  for (const auto& l : lines_of(world.err()))
    if (l.find("behind the wall clock") != std::string::npos) std::printf("%s\n", l.c_str());

  EXPECT_EQ(w.value("end_reason", ""), "finished");
  EXPECT_EQ(w.value("rooms_completed", -1), w.value("rooms_total", -2));
  EXPECT_EQ(w.value("hostages_harmed", -1), 0);
  EXPECT_GE(w.value("criminals_neutralised", -1), reference.value("criminals_neutralised", 99));
  EXPECT_GT(r["latency_ms"].value("median", 0.0), 0.0);
  EXPECT_GE(r["latency_ms"].value("p99", 0.0), r["latency_ms"].value("median", 0.0));
  EXPECT_GT(r["latency_ms"].value("frames", 0), 1000);
  fs::remove_all(dir);
}
