// The mission's state machine from scripted observations, without the
// simulator: synthetic camera frames (a dark floor; red criminals and green
// hostages drawn as upright boxes where the camera model puts a cylinder),
// line-sensor readings on or off the line, and time advancing at the camera
// rate. The scripted camera moves with the mission's own odometry of its
// commands (no slip), so a cylinder stays put in the world while the robot
// scans, turns to it and aims. Each test asserts the exact state sequence and
// the commands that matter.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "interlock_print.h"
#include "scripted_run.h"

namespace robocop::control {

namespace {

using namespace scripted;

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
