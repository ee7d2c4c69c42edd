#include "key_probes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>
#include <vector>

#include "control/mission_factory.h"
#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"
#include "sim/scoring.h"
#include "sim/simulation.h"
#include "vision/camera_model.h"
#include "vision/perception.h"

namespace robocop::testing {

namespace {

using robot::Command;
using robot::Observation;
using sim::Arena;
using sim::Pose;
using sim::Simulation;

// FNV-1a over bytes.
struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
  void num(double v) { bytes(&v, sizeof v); }
  void pose(const Pose& p) {
    num(p.x_m);
    num(p.y_m);
    num(p.theta_rad);
  }
  void mat(const cv::Mat& m) {
    num(m.cols);
    num(m.rows);
    for (int y = 0; y < m.rows; ++y) bytes(m.ptr(y), m.cols * m.elemSize());
  }
};

// A brain that answers a script.
class Scripted final : public robot::Controller {
public:
  explicit Scripted(std::function<Command(const Observation&)> script) : script_(std::move(script)) {}
  Command step(const Observation& obs) override { return script_(obs); }
  std::string name() const override { return "scripted"; }

private:
  std::function<Command(const Observation&)> script_;
};

// Passes the observation to `inner`, digesting the frames it gets and its commands.
class Watched final : public robot::Controller {
public:
  Watched(robot::Controller& inner, Digest& d) : inner_(inner), d_(d) {}
  Command step(const Observation& obs) override {
    if (obs.new_frame && obs.frame) d_.mat(*obs.frame);
    if (obs.new_frame && obs.frame_right) d_.mat(*obs.frame_right);
    const Command c = inner_.step(obs);
    d_.num(c.left);
    d_.num(c.right);
    d_.num(c.fire);
    d_.num(c.halt);
    return c;
  }
  std::string name() const override { return inner_.name(); }

private:
  robot::Controller& inner_;
  Digest& d_;
};

// Runs `sim` for `seconds` of sim time (or to its end), digesting every tick.
void run_for(Simulation& sim, robot::Controller& brain, double seconds, Digest& d) {
  sim::DirectActuation act;
  sim::TickInfo info;
  const auto ticks = static_cast<std::int64_t>(std::lround(seconds * sim.options().physics_hz));
  for (std::int64_t k = 0; k < ticks && sim.tick(brain, act, info); ++k) {
    d.pose(info.pose);
    for (double s : info.line_sensors) d.num(s);
    d.num(info.new_frame);
    d.num(info.collision);
    d.num(info.tackled);
    d.num(info.shot);
  }
  const sim::RunResult r = sim.result();
  for (const sim::ShotRecord& s : r.record.shots) {
    d.num(s.time_s);
    d.num(s.from_m.x);
    d.num(s.from_m.y);
    d.num(s.to_m.x);
    d.num(s.to_m.y);
    d.num(s.hit_target);
    d.num(s.hit_wall);
  }
  for (sim::TargetState t : r.record.target_states) d.num(static_cast<int>(t));
  d.num(sim.rounds_left());
  d.num(r.score.total());
  d.num(static_cast<double>(r.frames));
}

std::uint64_t scripted_run(const Arena& arena, const Pose& start, double seconds,
                           std::function<Command(const Observation&)> script) {
  sim::SimOptions opt;
  opt.render = false;
  Simulation sim(arena, opt);
  sim.set_pose(start);
  Digest d;
  Scripted brain(std::move(script));
  run_for(sim, brain, seconds, d);
  return d.h;
}

// Every term of the score non-zero, finished 100.5 s into the run.
std::uint64_t probe_score(const Arena& arena) {
  sim::Outcome o;
  o.criminals_total = 10;
  o.criminals_down = 3;
  o.hostages_total = 5;
  o.hostages_harmed = 1;
  o.collisions = 2;
  o.finished = true;
  o.sim_time_s = 100.5;
  const sim::ScoreBreakdown s = sim::score_run(arena.rules, o);
  Digest d;
  for (int v : {s.criminals, s.hostages_safe, s.hostages_harmed, s.collisions, s.time_bonus}) d.num(v);
  return d.h;
}

// Room 0 of the default arena: clear of its targets by more than the
// footprint's reach; the walls are 0.7 to 1.5 m away, the exit door opens on
// room 1 (farther than range_m).
constexpr Pose kSpinPose{1.3, 0.75, 0.0};
constexpr double kSpinDuty = 0.25;
constexpr double kSpinSeconds = 12.0;
std::uint64_t probe_shoot_spin(const Arena& arena) {
  return scripted_run(arena, kSpinPose, kSpinSeconds, [](const Observation& obs) {
    Command c;
    c.left = -kSpinDuty;
    c.right = kSpinDuty;
    c.fire = !obs.last_command.fire;  // a trigger edge every other tick
    return c;
  });
}

// 0.4 m west of the criminal at (1.85, 0.22), facing it: at 30 % duty the
// default robot touches it at 0.126 m/s, below tackle_speed_mps.
constexpr Pose kRamPose{1.45, 0.22, 0.0};
constexpr double kRamDuty = 0.3;
constexpr double kRamSeconds = 4.0;
std::uint64_t probe_ram(const Arena& arena) {
  return scripted_run(arena, kRamPose, kRamSeconds, [](const Observation&) {
    Command c;
    c.left = c.right = kRamDuty;
    return c;
  });
}

// 13 cm from the south wall: the default footprint's corners (0.141 m from
// the axle) reach it when the robot turns, a smaller one's do not.
constexpr Pose kScrapePose{0.6, 0.13, 0.0};
constexpr double kScrapeDuty = 0.3;
constexpr double kScrapeSeconds = 2.0;
std::uint64_t probe_scrape(const Arena& arena) {
  return scripted_run(arena, kScrapePose, kScrapeSeconds, [](const Observation&) {
    Command c;
    c.left = kScrapeDuty;
    c.right = -kScrapeDuty;
    return c;
  });
}

constexpr int kTourHeadings = 8;
// The tour's second pass sees the headlight's highlights: every other
// cylinder glossy and the floor with at least this sheen, so that the
// highlight keys (specular, shininess, floor_shininess) show.
constexpr double kTourFloorSheen = 0.3;
// Frames from each room's centre in kTourHeadings headings, standing targets
// (glossy as the arena says; in the glossy pass, every other one as well).
std::vector<cv::Mat> tour_frames(const Arena& arena, bool glossy_pass = false) {
  Arena shown = arena;
  if (glossy_pass) shown.lighting.floor_sheen = std::max(arena.lighting.floor_sheen, kTourFloorSheen);
  const sim::World world(shown);
  sim::CameraRenderer camera(world, sim::robot_as_run(shown).camera);
  std::vector<sim::TargetInstance> targets;
  for (const sim::FlatTarget& t : world.targets())
    targets.push_back({t.target.position_m, t.target.kind, false, t.target.glossy || (glossy_pass && targets.size() % 2)});
  std::vector<cv::Mat> frames;
  Rng rng(1);
  for (const sim::Room& room : arena.rooms)
    for (int k = 0; k < kTourHeadings; ++k) {
      const Pose p{room.origin_m.x + room.size_m.x / 2, room.origin_m.y + room.size_m.y / 2,
                   2 * std::numbers::pi * k / kTourHeadings};
      frames.emplace_back();
      camera.render(p, targets, rng, frames.back());
    }
  return frames;
}

std::uint64_t probe_tour(const Arena& arena) {
  Digest d;
  for (const bool glossy : {false, true})
    for (const cv::Mat& f : tour_frames(arena, glossy)) d.mat(f);
  return d.h;
}

constexpr double kMissionSeconds = 4.0;
std::uint64_t mission_run(const Arena& arena, const robot::RobotDescription& robot, const char* line, double seconds) {
  control::MissionSettings settings;
  settings.line = line;
  auto mission = control::make_mission_controller(robot, settings);
  Simulation sim(arena, {});
  Digest d;
  Watched brain(*mission, d);
  run_for(sim, brain, seconds, d);
  return d.h;
}

std::uint64_t probe_mission(const Arena& arena) {
  return mission_run(arena, sim::robot_as_run(arena), "sensors", kMissionSeconds);
}

void digest_targets(vision::Perception& p, const std::vector<cv::Mat>& frames, Digest& d) {
  for (const cv::Mat& f : frames) {
    for (const vision::Target& t : p.process(f)) {
      for (double v : {double(t.x), double(t.y), double(t.w), double(t.h), t.cx, t.cy, t.confidence, t.distance_m,
                       t.bearing_rad})
        d.num(v);
      d.num(static_cast<int>(t.kind));
    }
    d.mat(p.classes());
  }
}

// The door follower (`--line door`) fed perception's blobs of frames on a
// straight approach to room 0's exit door (from 1.7 m to 0.7 m, the door
// strips' tops in view from the start), with the true pose as odometry.
constexpr double kApproachY_m = 0.904;
constexpr double kApproachFrom_m = 0.3, kApproachTo_m = 1.3, kApproachStep_m = 0.1;
void door_approach(const Arena& arena, vision::Perception& p, Digest& d) {
  const sim::World world(arena);
  sim::CameraRenderer camera(world, sim::robot_as_run(arena).camera);
  std::vector<sim::TargetInstance> targets;
  for (const sim::FlatTarget& t : world.targets()) targets.push_back({t.target.position_m, t.target.kind, false});
  auto follower = control::make_line_follower("door", arena.robot, control::MissionParams{});
  Rng rng(1);
  cv::Mat frame;
  double t_s = 0.0;
  for (double x = kApproachFrom_m; x <= kApproachTo_m + 1e-9; x += kApproachStep_m, t_s += 0.5) {
    const Pose pose{x, kApproachY_m, 0.0};
    camera.render(pose, targets, rng, frame);
    p.process(frame);
    control::LineInput in;
    in.time_s = t_s;
    in.blobs = p.blobs();
    in.pose = &pose;
    follower->observe(in);
    const control::Steer s = follower->update(in);
    for (double v : {s.forward, s.turn, s.error}) d.num(v);
  }
}

std::uint64_t probe_as_given(const Arena& arena) {
  Digest d;
  vision::Perception p(vision::default_colours(), vision::camera_model_of(arena.robot));
  digest_targets(p, tour_frames(arena), d);
  door_approach(arena, p, d);
  return d.h;
}

constexpr ArenaProbe kProbes[] = {
    {"score", probe_score}, {"shoot_spin", probe_shoot_spin}, {"ram", probe_ram},         {"scrape", probe_scrape},
    {"tour", probe_tour},   {"mission", probe_mission},       {"as_given", probe_as_given},
};

}  // namespace

std::span<const ArenaProbe> arena_probes() { return kProbes; }

std::uint64_t colour_probe(const vision::ColourSet& colours) {
  static const Arena arena = sim::default_arena();
  static const std::vector<cv::Mat> frames = tour_frames(arena);
  vision::Perception p(colours, vision::camera_model_of(sim::robot_as_run(arena)));
  Digest d;
  digest_targets(p, frames, d);
  return d.h;
}

}  // namespace robocop::testing
