// The mission's observer (mission_observer.h), from scripted observations
// without the simulator: it hears every state change (the transitions()
// list), each engagement, each trigger pull on the tick it is pulled, each
// refusal with the interlock's reason, a halt with its fault, every frame
// with what vision found and the target aimed at — and a mission with an
// observer commands exactly what one without commands.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/mission_observer.h"
#include "scripted_run.h"

namespace robocop::control {
namespace {

using namespace scripted;

struct Heard final : MissionObserver {
  std::vector<MissionEvent> events;
  int frames = 0, frames_aimed = 0, criminals_seen = 0, steers = 0;
  void on_event(const MissionEvent& e) override { events.push_back(e); }
  void on_frame(const MissionFrame& f) override {
    ++frames;
    if (f.aimed) {
      ++frames_aimed;
      EXPECT_EQ(f.aimed->kind, vision::ColourClass::Criminal);
      EXPECT_GE(f.aimed, f.targets.data());
      EXPECT_LT(f.aimed, f.targets.data() + f.targets.size());
    }
    for (const vision::Target& t : f.targets) criminals_seen += t.kind == vision::ColourClass::Criminal;
    EXPECT_NE(f.line_mask, nullptr);
  }
  void on_steer(double, const Steer&) override { ++steers; }
  std::vector<const MissionEvent*> of(MissionEventKind k) const {
    std::vector<const MissionEvent*> out;
    for (const MissionEvent& e : events)
      if (e.kind == k) out.push_back(&e);
    return out;
  }
};

// The hostage-beside scenario of test_mission_states.cpp, to the second peek's aim.
std::vector<Command> run_refused(Heard* heard, std::vector<std::pair<double, MissionController::State>>* transitions) {
  ScriptedRun run;
  if (heard) run.observe(heard);
  const Vec2 right_of = rotate(Vec2{0.0, -0.10}, std::atan2(kCriminalAt.y, kCriminalAt.x));
  run.world = {{kCriminalAt, true}, {kCriminalAt + right_of, false}};
  std::vector<Command> commands;
  run.run_until([&](const Command& c) {
    commands.push_back(c);
    return run.mission().shots_refused() == 2;
  }, 30.0);
  if (transitions) *transitions = run.mission().transitions();
  return commands;
}

bool same(const std::vector<Command>& a, const std::vector<Command>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].left != b[i].left || a[i].right != b[i].right || a[i].fire != b[i].fire || a[i].halt != b[i].halt)
      return false;
  return true;
}

TEST(MissionObserver, HearsEveryStateChangeAndRefusalAndChangesNoCommand) {
  Heard heard;
  std::vector<std::pair<double, MissionController::State>> transitions;
  const std::vector<Command> watched = run_refused(&heard, &transitions);
  const std::vector<Command> alone = run_refused(nullptr, nullptr);
  EXPECT_TRUE(same(watched, alone)) << "the observer changed what the mission commanded";

  const auto states = heard.of(MissionEventKind::State);
  ASSERT_EQ(states.size() + 1, transitions.size());  // all but the initial Start
  for (size_t i = 0; i < states.size(); ++i) {
    EXPECT_DOUBLE_EQ(states[i]->time_s, transitions[i + 1].first);
    EXPECT_STREQ(states[i]->state, MissionController::state_name(transitions[i + 1].second));
  }
  const auto refused = heard.of(MissionEventKind::Refused);
  ASSERT_EQ(refused.size(), 2u);
  for (const MissionEvent* e : refused) {
    EXPECT_EQ(e->detail, "hostage near the line of fire");
    EXPECT_GE(e->track, 0);
  }
  EXPECT_EQ(heard.of(MissionEventKind::Engage).size(), 2u);  // the scan's choice, then the peek's
  EXPECT_TRUE(heard.of(MissionEventKind::Fire).empty());
  EXPECT_EQ(heard.frames, static_cast<int>(watched.size()));  // a frame every tick in the script
  EXPECT_GT(heard.frames_aimed, 0);
  EXPECT_GT(heard.criminals_seen, 0);
  EXPECT_GT(heard.steers, 0);
}

TEST(MissionObserver, HearsTheShotOnTheTickTheTriggerIsPulledAndTheHit) {
  ScriptedRun run;
  Heard heard;
  run.observe(&heard);
  run.world = {{kCriminalAt, true}};
  ASSERT_TRUE(run.run_until([&](const Command& c) {
    if (c.fire) run.world[0].standing = false;
    return run.mission().state() == State::Realign;
  }, 18.0));
  ASSERT_EQ(run.fire_ticks.size(), 1u);
  const auto fire = heard.of(MissionEventKind::Fire);
  ASSERT_EQ(fire.size(), 1u);
  EXPECT_DOUBLE_EQ(fire[0]->time_s, run.fire_ticks[0] / kFrameRateHz);
  EXPECT_EQ(fire[0]->detail.rfind("at ", 0), 0u) << fire[0]->detail;  // "at 0.97 m"
  EXPECT_STREQ(fire[0]->state, "aim");  // the trigger is pulled in aim, which then hands over to verify
  const auto down = heard.of(MissionEventKind::Neutralised);
  ASSERT_EQ(down.size(), 1u);
  EXPECT_EQ(down[0]->track, fire[0]->track);
  EXPECT_GT(down[0]->time_s, fire[0]->time_s);
  run.observe(nullptr);  // unset: the mission goes on without it
  run.tick();
}

TEST(MissionObserver, HearsTheFaultThatHaltsIt) {
  ScriptedRun run;
  Heard heard;
  run.observe(&heard);
  ASSERT_TRUE(run.run_until_state(State::Scan, 1.0));
  run.camera_on = false;
  ASSERT_TRUE(run.run_until(halted, 1.0));
  const auto halt = heard.of(MissionEventKind::Halt);
  ASSERT_EQ(halt.size(), 1u);
  EXPECT_EQ(halt[0]->detail, "camera frames stopped arriving");
  EXPECT_STREQ(halt[0]->state, "halted");
  EXPECT_STREQ(to_string(MissionEventKind::Halt), "halt");
  EXPECT_STREQ(to_string(MissionEventKind::LostSight), "lost_sight");
}

}  // namespace
}  // namespace robocop::control
