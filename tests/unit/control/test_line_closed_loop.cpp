// Closed loop in the simulator: each line follower alone (line_drive.h) must
// drive the whole line of several arenas — the default one and generated ones
// — out of the last exit door with no wall collision, in the dark (ambient 0),
// dim (0.1) and lit (1.0). Each run prints one row of the comparison table in
// docs/line_following.md: finished, collisions, mean and max distance of the
// true axle centre from the dense line, simulated time.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "control/line_fit.h"
#include "control/line_sensors_follow.h"
#include "control/line_tutorial.h"
#include "line_drive.h"
#include "sim/actuation.h"
#include "sim/arena_generator.h"
#include "sim/simulation.h"

namespace {

using namespace robocop;

struct ArenaCase {
  std::string name;
  sim::Arena arena;
};

std::vector<ArenaCase> arenas() {
  std::vector<ArenaCase> v;
  v.push_back({"default", sim::default_arena()});
  // The whole matrix of docs/line_following.md with ROBOCOP_FULL_LINE_MATRIX=1;
  // by default (CI, under sanitizers) two arenas at the two ends of the light.
  const bool full = std::getenv("ROBOCOP_FULL_LINE_MATRIX") != nullptr;
  for (std::uint64_t seed : {3u, 5u, 8u})
    if (full || seed == 3u) v.push_back({"gen" + std::to_string(seed), sim::generate_arena(seed)});
  return v;
}

std::unique_ptr<control::LineFollower> make_follower(const std::string& kind, const sim::Arena& arena) {
  if (kind == "tutorial") return std::make_unique<control::TutorialLineFollower>();
  if (kind == "fit") {
    control::FitLineParams p;
    p.camera = vision::camera_model_of(sim::robot_as_run(arena));
    p.camera_forward_m = arena.robot.camera.forward_m;
    return std::make_unique<control::FitLineFollower>(p);
  }
  control::SensorLineParams p;
  p.spacing_m = arena.robot.line_sensors.spacing_m;
  return std::make_unique<control::SensorLineFollower>(p);
}

struct RunStats {
  bool finished = false;
  int collisions = 0;
  double mean_err_m = 0.0, max_err_m = 0.0, time_s = 0.0;
  std::string end;
};

RunStats run_one(const std::string& kind, sim::Arena arena) {
  arena.rules.time_limit_s = 150.0;
  sim::SimOptions opt;
  opt.render = kind != "sensors";
  opt.seed = 7;
  sim::Simulation sim(arena, opt);
  auto follower = make_follower(kind, sim.world().arena());
  linetest::LineDriveController ctl(*follower, sim.world().arena(), kind != "sensors");
  sim::DirectActuation act;
  linetest::LineErrorMeter meter(sim.world().line());
  const bool trace = std::getenv("LINE_TRACE") != nullptr;
  const sim::RunResult r = sim.run(ctl, act, [&](const sim::TickInfo& t, const sim::Simulation& s) {
    meter.add(s.pose());
    if (trace && t.collision) std::printf("COLLISION at t %.2f pose %.3f %.3f %.1f\n", t.time_s, s.pose().x_m, s.pose().y_m, s.pose().theta_rad * 57.3);
    if (trace && t.new_frame && std::getenv("LINE_DUMP_AT") && std::abs(t.time_s - std::atof(std::getenv("LINE_DUMP_AT"))) < 0.02)
      cv::imwrite("/tmp/line_at.png", s.last_frame());
    if (trace && t.new_frame)
    {
      std::printf("t %.2f pose %.3f %.3f %.1f err %.3f cmd %.2f %.2f", t.time_s, s.pose().x_m, s.pose().y_m,
                  s.pose().theta_rad * 57.3, meter.last(), t.command.left, t.command.right);
      if (const auto* fit = dynamic_cast<const control::FitLineFollower*>(follower.get()); fit && fit->last_fit())
        std::printf(" fit a %.3f b %.2f off %.3f n %d/%d %.2f..%.2f", fit->last_fit()->a_m, fit->last_fit()->b,
                    fit->last_fit()->offset_m, fit->last_fit()->points, fit->last_fit()->tracked,
                    fit->last_fit()->near_m, fit->last_fit()->far_m);
      std::printf("\n");
    }
  });
  RunStats st;
  st.finished = r.outcome.finished;
  st.collisions = r.outcome.collisions;
  st.mean_err_m = meter.mean();
  st.max_err_m = meter.max();
  st.time_s = r.outcome.sim_time_s;
  st.end = r.end_reason;
  return st;
}

// Runs known to fail, reported in docs/line_following.md and printed here
// instead of asserted: fit on gen5 at ambient 0.1 — at the last exit the
// headlight-lit white wall is vision's Line class and the fit tracks its base
// into the corner (one collision, stuck there).
bool known_failure(const std::string& kind, const std::string& arena, double ambient) {
  return kind == "fit" && arena == "gen5" && std::abs(ambient - 0.1) < 1e-9;
}

// Mean distance from the line [m] each follower must keep on these runs:
// measured 3.8–4.0 mm (sensors), 48.5–50.5 mm (tutorial), 53.0–54.8 mm (fit)
// on the default arena and gen3 at ambient 0 and 1; the bound is the worst
// measured value plus about 10 % (a change that makes a follower wander
// measurably fails here).
double max_mean_error_m(const std::string& kind) {
  if (kind == "sensors") return 0.0045;
  if (kind == "tutorial") return 0.0555;
  return 0.0600;  // fit
}

class LineClosedLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(LineClosedLoop, FollowsEveryArenaToTheLastExit) {
  const std::string kind = GetParam();
  const char* only = std::getenv("LINE_ONLY");  // "default@0.1": one run, for tracing
  for (const auto& a : arenas()) {
    for (double ambient : {0.0, 0.1, 1.0}) {
      if (std::getenv("ROBOCOP_FULL_LINE_MATRIX") == nullptr && ambient == 0.1) continue;
      if (only && a.name + "@" + std::to_string(ambient).substr(0, 3) != only) continue;
      sim::Arena arena = a.arena;
      arena.lighting.ambient = ambient;
      const RunStats st = run_one(kind, arena);
      std::printf("| %-8s | %-7s | %.1f | %-3s | %d | %.1f | %.1f | %.1f | %s\n", kind.c_str(), a.name.c_str(), ambient,
                  st.finished ? "yes" : "no", st.collisions, st.mean_err_m * 1000.0, st.max_err_m * 1000.0, st.time_s,
                  st.end.c_str());
      if (known_failure(kind, a.name, ambient)) {
        std::printf("  (known failure, not asserted: %s)\n", st.finished && st.collisions == 0 ? "passed now — remove it from the list" : "still failing");
        continue;
      }
      EXPECT_TRUE(st.finished) << kind << " on " << a.name << " at ambient " << ambient << ": " << st.end;
      EXPECT_EQ(st.collisions, 0) << kind << " on " << a.name << " at ambient " << ambient;
      EXPECT_LE(st.mean_err_m, max_mean_error_m(kind)) << kind << " on " << a.name << " at ambient " << ambient;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Followers, LineClosedLoop, ::testing::Values("tutorial", "fit", "sensors"),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

}  // namespace
