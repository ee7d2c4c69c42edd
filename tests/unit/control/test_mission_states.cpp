// The mission's state machine from scripted observations, without the
// simulator: synthetic camera frames (a dark floor; red criminals and green
// hostages drawn as upright boxes where the camera model puts a cylinder),
// line-sensor readings on or off the line, and time advancing at the camera
// rate. The scripted camera moves with the mission's own odometry of its
// commands (no slip), so a cylinder stays put in the world while the robot
// scans, turns to it and aims. Each test asserts the exact state sequence and
// the commands that matter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "control/mission_factory.h"
#include "interlock_print.h"
#include "control/odometry.h"
#include "robot/description.h"
#include "vision/colour_model.h"
#include "vision/perception.h"

namespace robocop::control {

void PrintTo(MissionController::State s, std::ostream* os) { *os << MissionController::state_name(s); }

namespace {

using State = MissionController::State;

constexpr double kFrameRateHz = 30.0;
constexpr LineSensorReadings kOnLine{120, 130, 900, 125, 118};   // the middle sensor over the white line
constexpr LineSensorReadings kOffLine{120, 130, 126, 125, 118};  // all over the dark floor
const cv::Scalar kFloorBgr(8, 8, 8);
const cv::Scalar kCriminalBgr(20, 22, 160);
const cv::Scalar kHostageBgr(30, 140, 35);

struct Cylinder {
  Vec2 axis_m;          // in the odometry frame (the start pose)
  bool criminal = true;
  bool standing = true;
};

// The box an upright cylinder fills in the image when its axis is at
// `rel_m` from the camera (x forward, y left), or an empty rect when it is
// behind or too near: its rows from the camera model, a cylinder's width at
// its distance (no lean: an upright rectangle).
cv::Rect cylinder_box(const vision::CameraModel& cam, Vec2 rel_m) {
  const double near = rel_m.x - cam.target_diameter_m / 2;
  if (near < 0.2) return {};
  const double col = cam.cx() - cam.focal_px() * rel_m.y / rel_m.x;
  const double top = *cam.row_of(near, cam.target_height_m), bottom = *cam.row_of(near, 0.0);
  const double w = cam.width_rows_at(near);
  return {static_cast<int>(std::lround(col - w / 2)), static_cast<int>(std::lround(top)),
          static_cast<int>(std::lround(w)), static_cast<int>(std::lround(bottom - top))};
}

// A dark frame with the standing cylinders drawn as seen from `pose`; `tick`
// varies row 0 below the colours' darkest level (a live camera's noise: a
// frozen one repeats itself exactly).
cv::Mat render(const vision::CameraModel& cam, const robot::RobotDescription& robot, const robot::Pose& pose,
               const std::vector<Cylinder>& world, int tick) {
  cv::Mat frame(cam.height_px, cam.width_px, CV_8UC3, kFloorBgr);
  if (tick >= 0) frame.row(0).setTo(cv::Scalar::all(1 + tick % 5));
  const Vec2 camera = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * robot.camera.forward_m;
  for (const Cylinder& c : world) {
    if (!c.standing) continue;
    const cv::Rect box = cylinder_box(cam, rotate(c.axis_m - camera, -pose.theta_rad));
    if (box.area() > 0) cv::rectangle(frame, box, c.criminal ? kCriminalBgr : kHostageBgr, cv::FILLED);
  }
  return frame;
}

// Observations at the camera rate, one control tick per frame.
class ScriptedRun {
public:
  explicit ScriptedRun(MissionSettings settings = {}, MissionParams params = {})
      : camera_(vision::camera_model_of(robot_)),
        odometry_(robot_),
        mission_(make_mission_controller(robot_, settings, params)) {}

  Command tick() {
    const double t = ticks_ / kFrameRateHz;
    odometry_.advance(t, last_.left, last_.right);  // as the mission's own odometry does
    Observation obs;
    obs.time_s = t;
    obs.line_sensors = sensors;
    obs.last_command = last_;
    if (camera_on) {
      frame_ = render(camera_, robot_, odometry_.pose(), world, frozen ? -1 : ticks_);
      frame_time_s_ = t;
      obs.new_frame = true;
    }
    if (!frame_.empty()) {
      obs.frame = &frame_;
      obs.frame_time_s = frame_time_s_;
    }
    last_ = mission_->step(obs);
    if (last_.fire) fire_ticks.push_back(ticks_);
    ++ticks_;
    return last_;
  }
  // Ticks until `done` holds after a tick, at most `max_s` of mission time.
  bool run_until(const std::function<bool(const Command&)>& done, double max_s) {
    for (const int end = ticks_ + static_cast<int>(max_s * kFrameRateHz); ticks_ < end;)
      if (done(tick())) return true;
    return false;
  }
  bool run_until_state(State s, double max_s) {
    return run_until([&](const Command&) { return mission_->state() == s; }, max_s);
  }
  std::vector<State> states() const {
    std::vector<State> out;
    for (const auto& [t, s] : mission_->transitions()) out.push_back(s);
    return out;
  }
  double entered_s(State s, int nth = 0) const {
    for (const auto& [t, st] : mission_->transitions())
      if (st == s && nth-- == 0) return t;
    return -1.0;
  }
  double now_s() const { return (ticks_ - 1) / kFrameRateHz; }

  const MissionController& mission() const { return *mission_; }
  const vision::CameraModel& camera() const { return camera_; }
  const robot::Pose& pose() const { return odometry_.pose(); }

  LineSensorReadings sensors = kOnLine;
  std::vector<Cylinder> world;
  bool camera_on = true;
  bool frozen = false;
  std::vector<int> fire_ticks;

private:
  robot::RobotDescription robot_;
  vision::CameraModel camera_;
  Odometry odometry_;
  std::unique_ptr<MissionController> mission_;
  cv::Mat frame_;
  double frame_time_s_ = 0.0;
  Command last_;
  int ticks_ = 0;
};

bool halted(const Command& c) { return c.halt; }

// A criminal 1 m away, 40° left of the start heading.
const Vec2 kCriminalAt = unit(40.0 * std::numbers::pi / 180.0) * 1.0;

// The station at the start, up to the end of its scan.
void scan_first_station(ScriptedRun& run) {
  ASSERT_TRUE(run.run_until_state(State::Choose, 6.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose}));
}

int confirmed_criminals(const MissionController& m) {
  return static_cast<int>(std::count_if(m.tracker().tracks().begin(), m.tracker().tracks().end(),
                                        [&](const Track& t) { return m.tracker().confirmed_criminal(t); }));
}

TEST(MissionStates, SyntheticFramesGiveTheDetectionsTheScriptsNeed) {
  const robot::RobotDescription robot;
  const vision::CameraModel cam = vision::camera_model_of(robot);
  vision::Perception perception(vision::default_colours(), cam);
  EXPECT_TRUE(perception.process(render(cam, robot, {}, {}, 0)).empty());
  // A criminal straight ahead at 1 m, and the same beside a hostage.
  const std::vector<Cylinder> alone{{{1.08, 0.0}, true}};
  auto targets = perception.process(render(cam, robot, {}, alone, 0));
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_EQ(targets[0].kind, vision::ColourClass::Criminal);
  EXPECT_NEAR(targets[0].distance_m, 1.0, 0.08);
  EXPECT_NEAR(targets[0].bearing_rad, 0.0, 0.01);
  EXPECT_GE(targets[0].confidence, 0.3);
  const std::vector<Cylinder> pair{{{1.08, 0.0}, true}, {{1.08, -0.10}, false}};
  targets = perception.process(render(cam, robot, {}, pair, 0));
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].kind, vision::ColourClass::Criminal);
  EXPECT_EQ(targets[1].kind, vision::ColourClass::Hostage);
  // Off the axis too (seen during a scan).
  targets = perception.process(render(cam, robot, {}, {{{1.0, 0.4}, true}}, 0));
  ASSERT_EQ(targets.size(), 1u);
  EXPECT_GT(targets[0].bearing_rad, 0.3);
}

TEST(MissionStates, StartFollowsOnceTheSensorsSeeTheLine) {
  ScriptedRun run;
  // Standing still for start_wait_s, then Follow, and at once the first station.
  const Command first = run.tick();
  EXPECT_EQ(first.left, 0.0);
  EXPECT_EQ(first.right, 0.0);
  ASSERT_TRUE(run.run_until_state(State::Follow, 1.0));
  EXPECT_NEAR(run.entered_s(State::Follow), 0.2, 1e-9);
  // An empty room: a full scan, nothing to choose, back on the heading, on along the line.
  ASSERT_TRUE(run.run_until_state(State::Scan, 1.0));
  const Command scanning = run.tick();
  EXPECT_EQ(scanning.left, -0.5);
  EXPECT_EQ(scanning.right, 0.5);
  ASSERT_TRUE(run.run_until_state(State::Follow, 8.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::Realign, State::Follow}));
  EXPECT_NEAR(std::remainder(run.pose().theta_rad, 2 * std::numbers::pi), 0.0, 1.5 * std::numbers::pi / 180);
  // Following a centred line: straight on at cruise duty.
  const Command cruise = run.tick();
  EXPECT_DOUBLE_EQ(cruise.left, 0.85);
  EXPECT_DOUBLE_EQ(cruise.right, 0.85);
  EXPECT_FALSE(cruise.fire);
  EXPECT_EQ(run.mission().shots_requested(), 0);
}

TEST(MissionStates, NoLineAtTheStartSearchesOneTurnThenHalts) {
  ScriptedRun run;
  run.sensors = kOffLine;
  ASSERT_TRUE(run.run_until_state(State::Search, 1.0));
  const Command searching = run.tick();
  EXPECT_EQ(searching.left, -0.5);
  EXPECT_EQ(searching.right, 0.5);
  ASSERT_TRUE(run.run_until(halted, 10.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Search, State::Halted}));
  const Command stop = run.tick();
  EXPECT_TRUE(stop.halt);
  EXPECT_EQ(stop.halt_reason, "no line visible at the start");
  EXPECT_EQ(stop.left, 0.0);
  EXPECT_EQ(stop.right, 0.0);
  // It gave up after one full turn (~2.6 rad/s), well before search_timeout_s, facing as it started.
  EXPECT_GT(run.entered_s(State::Halted), 2.2);
  EXPECT_LT(run.entered_s(State::Halted), 3.5);
  EXPECT_LT(std::fabs(wrap_angle(run.pose().theta_rad)), 0.15);
}

TEST(MissionStates, SearchFollowsWhenTheLineComesUnderTheSensors) {
  ScriptedRun run;
  run.sensors = kOffLine;
  ASSERT_TRUE(run.run_until_state(State::Search, 1.0));
  ASSERT_FALSE(run.run_until_state(State::Follow, 1.0));
  run.sensors = kOnLine;
  run.tick();
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Search, State::Follow}));
}

TEST(MissionStates, LineLostTooLongHalts) {
  ScriptedRun run;
  ASSERT_TRUE(run.run_until_state(State::Realign, 8.0));
  ASSERT_TRUE(run.run_until_state(State::Follow, 4.0));
  ASSERT_FALSE(run.run_until(halted, 1.0));
  run.sensors = kOffLine;
  // First straight on through the door where the line ends, at coast_duty_frac of cruise.
  const Command coast = run.tick();
  const double lost_s = run.now_s();
  EXPECT_DOUBLE_EQ(coast.left, 0.85 * 0.7);
  EXPECT_DOUBLE_EQ(coast.right, 0.85 * 0.7);
  ASSERT_TRUE(run.run_until(halted, 4.0));
  EXPECT_EQ(run.mission().transitions().back().second, State::Halted);
  EXPECT_EQ(run.tick().halt_reason, "line lost");
  EXPECT_GT(run.entered_s(State::Halted) - lost_s, 3.0);
  EXPECT_LT(run.entered_s(State::Halted) - lost_s, 3.0 + 1.5 / kFrameRateHz);
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::Realign, State::Follow, State::Halted}));
}

TEST(MissionStates, FramesThatStopHalt) {
  ScriptedRun run;
  ASSERT_TRUE(run.run_until_state(State::Scan, 1.0));
  run.camera_on = false;
  const double last_frame_s = run.now_s();
  ASSERT_TRUE(run.run_until(halted, 1.0));
  EXPECT_EQ(run.tick().halt_reason, "camera frames stopped arriving");
  EXPECT_GT(run.entered_s(State::Halted) - last_frame_s, 0.5);
  EXPECT_LT(run.entered_s(State::Halted) - last_frame_s, 0.5 + 1.5 / kFrameRateHz);
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Halted}));
}

TEST(MissionStates, NoFramesAtAllHalt) {
  ScriptedRun run;
  run.camera_on = false;
  ASSERT_TRUE(run.run_until(halted, 1.0));
  EXPECT_EQ(run.tick().halt_reason, "no camera frames");
  EXPECT_GT(run.entered_s(State::Halted), 0.5);
}

TEST(MissionStates, FrozenFramesHaltOnTheNinthIdenticalFrame) {
  ScriptedRun run;
  run.frozen = true;
  for (int i = 0; i < 8; ++i) EXPECT_FALSE(run.tick().halt) << "frame " << i;
  const Command c = run.tick();
  EXPECT_TRUE(c.halt);
  EXPECT_EQ(c.halt_reason, "camera frames frozen");
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Halted}));
}

TEST(MissionStates, AStationEngagesAConfirmedCriminalAndFiresOnceWhenCleared) {
  ScriptedRun run;
  run.world = {{kCriminalAt, true}};
  scan_first_station(run);
  EXPECT_EQ(confirmed_criminals(run.mission()), 1);
  // Turn to it, aim, fire once the interlock clears; it falls.
  ASSERT_TRUE(run.run_until([&](const Command& c) {
    if (c.fire) run.world[0].standing = false;
    return run.mission().state() == State::Realign;
  }, 12.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::TurnTo, State::Aim, State::Verify, State::Choose,
                                              State::Realign}));
  ASSERT_EQ(run.fire_ticks.size(), 1u);
  // The trigger was pulled on the tick Aim handed over to Verify, cleared by the interlock.
  EXPECT_NEAR(run.fire_ticks[0] / kFrameRateHz, run.entered_s(State::Verify), 1e-9);
  EXPECT_EQ(run.mission().last_interlock_reason(), InterlockReason::Clear);
  EXPECT_EQ(run.mission().shots_requested(), 1);
  EXPECT_EQ(run.mission().shots_refused(), 0);
  EXPECT_TRUE(run.mission().refusals().empty());
  // It aimed along the criminal's bearing, and marked it down.
  EXPECT_NEAR(run.pose().theta_rad, std::atan2(kCriminalAt.y, kCriminalAt.x), 3.0 * std::numbers::pi / 180);
  const auto& tracks = run.mission().tracker().tracks();
  EXPECT_EQ(std::count_if(tracks.begin(), tracks.end(), [](const Track& t) { return t.neutralised; }), 1);
  ASSERT_TRUE(run.run_until_state(State::Follow, 4.0));
  EXPECT_EQ(run.fire_ticks.size(), 1u);
}

TEST(MissionStates, ACriminalThatStaysUpIsShotAtMostThreeTimesThenAbandoned) {
  ScriptedRun run;
  run.world = {{kCriminalAt, true}};
  scan_first_station(run);
  ASSERT_TRUE(run.run_until_state(State::Realign, 20.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::TurnTo, State::Aim, State::Verify, State::Aim, State::Verify,
                                              State::Aim, State::Verify, State::Choose, State::Realign}));
  EXPECT_EQ(run.fire_ticks.size(), 3u);
  EXPECT_EQ(run.mission().shots_requested(), 3);
  const auto& tracks = run.mission().tracker().tracks();
  EXPECT_EQ(std::count_if(tracks.begin(), tracks.end(), [](const Track& t) { return t.abandoned; }), 1);
}

TEST(MissionStates, ACriminalGoneFromViewWhileAimingIsGivenUpAfterTwelveFrames) {
  ScriptedRun run;
  run.world = {{kCriminalAt, true}};
  scan_first_station(run);
  ASSERT_TRUE(run.run_until_state(State::Aim, 4.0));
  run.world[0].standing = false;  // gone before a shot
  const double aim_s = run.entered_s(State::Aim);
  ASSERT_TRUE(run.run_until_state(State::Choose, 2.0));
  // Twelve frames without it are tolerated (held still); the thirteenth gives it up.
  EXPECT_NEAR(run.now_s() - aim_s, 13 / kFrameRateHz, 1e-9);
  ASSERT_TRUE(run.run_until_state(State::Realign, 1.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::TurnTo, State::Aim, State::Choose, State::Realign}));
  EXPECT_TRUE(run.fire_ticks.empty());
  EXPECT_EQ(run.mission().shots_refused(), 0);
}

TEST(MissionStates, AHostageBesideTheCriminalBlocksTheShotAndKeepsItPending) {
  ScriptedRun run;
  // Touching it on its right, at the same distance.
  const Vec2 right_of = rotate(Vec2{0.0, -0.10}, std::atan2(kCriminalAt.y, kCriminalAt.x));
  run.world = {{kCriminalAt, true}, {kCriminalAt + right_of, false}};
  scan_first_station(run);
  ASSERT_TRUE(run.run_until_state(State::Follow, 12.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::TurnTo, State::Aim, State::Choose, State::Realign,
                                              State::Follow}));
  EXPECT_TRUE(run.fire_ticks.empty());
  EXPECT_EQ(run.mission().last_interlock_reason(), InterlockReason::HostageInLineOfFire);
  EXPECT_EQ(run.mission().shots_refused(), 1);
  EXPECT_EQ(run.mission().refusals(), (std::map<std::string, int>{{"hostage near the line of fire", 1}}));
  // Pending: the next stop comes after peek_spacing_m, not station_spacing_m,
  // and turns straight to it (no scan) to ask again.
  const double from_m = run.mission().odometry().distance_m();
  ASSERT_TRUE(run.run_until_state(State::Settle, 4.0));
  EXPECT_NEAR(run.mission().odometry().distance_m() - from_m, 0.2, 0.02);
  ASSERT_TRUE(run.run_until_state(State::Aim, 4.0));
  const std::vector<State> all = run.states();
  EXPECT_EQ(std::vector<State>(all.end() - 4, all.end()),
            (std::vector<State>{State::Settle, State::Choose, State::TurnTo, State::Aim}));
  ASSERT_TRUE(run.run_until_state(State::Choose, 4.0));
  EXPECT_TRUE(run.fire_ticks.empty());
  EXPECT_EQ(run.mission().shots_refused(), 2);
  EXPECT_EQ(run.mission().last_interlock_reason(), InterlockReason::HostageInLineOfFire);
}

TEST(MissionStates, TackleModeDrivesOutAndBackAndNeverFires) {
  MissionSettings settings;
  settings.tackle = true;
  ScriptedRun run(settings);
  run.world = {{kCriminalAt, true}};
  scan_first_station(run);
  ASSERT_TRUE(run.run_until_state(State::TackleOut, 10.0));
  const double out_from_m = run.mission().odometry().distance_m();
  const Command out = run.tick();
  EXPECT_EQ(out.left, 0.85);
  EXPECT_EQ(out.right, 0.85);
  ASSERT_TRUE(run.run_until_state(State::TackleBack, 5.0));
  run.world[0].standing = false;  // knocked over
  // The outward length: its distance from the camera less its radius, plus the push.
  EXPECT_NEAR(run.mission().odometry().distance_m() - out_from_m, 1.0 - 0.08 - 0.05 + 0.03, 0.03);
  const Command back = run.tick();
  EXPECT_EQ(back.left, -0.5);
  EXPECT_EQ(back.right, -0.5);
  ASSERT_TRUE(run.run_until_state(State::Realign, 8.0));
  EXPECT_EQ(run.states(), (std::vector<State>{State::Start, State::Follow, State::Settle, State::Scan, State::Choose,
                                              State::TurnTo, State::Aim, State::TackleOut, State::TackleBack,
                                              State::Verify, State::Choose, State::Realign}));
  EXPECT_TRUE(run.fire_ticks.empty());
  EXPECT_EQ(run.mission().shots_requested(), 0);
  EXPECT_EQ(run.mission().last_interlock_reason(), InterlockReason::Clear);
  const auto& tracks = run.mission().tracker().tracks();
  EXPECT_EQ(std::count_if(tracks.begin(), tracks.end(), [](const Track& t) { return t.neutralised; }), 1);
}

}  // namespace
}  // namespace robocop::control
