// LinkRobot against the firmware's protocol handler over an in-memory wire
// with a virtual clock: exact commands, retries without double execution,
// lossy-wire safety, failsafe timing and heartbeats.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>

#include "common/errors.h"
#include "fake_firmware.h"
#include "io/link_robot.h"

namespace {

using robocop::test::FakeFirmware;
using robocop::test::LossyChannel;

// Host <-> fake firmware. Bytes written reach the firmware at once (through
// `up`); its answers come back through `down`. read() with nothing pending
// advances the virtual clock by the whole timeout. Each read also costs
// 0.2 ms so that time passes while talking.
class MemoryWire final : public robocop::io::ByteLink {
public:
  MemoryWire(FakeFirmware& fw, LossyChannel& up, LossyChannel& down) : fw_(fw), up_(up), down_(down) {}
  void write(std::span<const std::uint8_t> bytes) override {
    if (drop_all_) return;
    for (std::uint8_t b : up_.pass({bytes.begin(), bytes.end()})) fw_.rx(b, ms());
    for (std::uint8_t b : down_.pass(fw_.take_tx())) pending_.push_back(b);
  }
  std::size_t read(std::span<std::uint8_t> buf, double timeout_s) override {
    if (pending_.empty()) {
      advance(timeout_s);
      return 0;
    }
    advance(0.0002);
    std::size_t n = 0;
    while (n < buf.size() && !pending_.empty()) {
      buf[n++] = pending_.front();
      pending_.pop_front();
    }
    return n;
  }
  double now_s() override { return t_; }
  void advance(double dt) {
    t_ += dt;
    fw_.poll(ms());
  }
  std::uint16_t ms() const { return static_cast<std::uint16_t>(static_cast<long>(t_ * 1000.0) & 0xFFFF); }
  bool drop_all_ = false;

private:
  FakeFirmware& fw_;
  LossyChannel& up_;
  LossyChannel& down_;
  std::deque<std::uint8_t> pending_;
  double t_ = 0.0;
};

struct Rig {
  FakeFirmware fw;
  LossyChannel up{1, 0, 0};
  LossyChannel down{2, 0, 0};
  MemoryWire wire{fw, up, down};
};

}  // namespace

TEST(LinkRobot, SetWheelsIsExecutedExactlyInPerMille) {
  Rig r;
  robocop::io::LinkRobot robot(r.wire);
  robot.set_wheels(0.5, -0.25);
  EXPECT_EQ(r.fw.wheels(), std::make_pair(500, -250));
  robot.set_wheels(0.0004, -0.0006);  // rounds to nearest per mille
  EXPECT_EQ(r.fw.wheels(), std::make_pair(0, -1));
  robot.set_wheels(1.0, -1.0);
  EXPECT_EQ(r.fw.wheels(), std::make_pair(1000, -1000));
  robot.stop();
  EXPECT_EQ(r.fw.wheels(), std::make_pair(0, 0));
  EXPECT_EQ(robot.stats().retries, 0u);
}

TEST(LinkRobot, RejectsNonFiniteOrOutOfRangeDuty) {
  Rig r;
  robocop::io::LinkRobot robot(r.wire);
  EXPECT_THROW(robot.set_wheels(std::nan(""), 0), robocop::InputError);
  EXPECT_THROW(robot.set_wheels(0, 1.01), robocop::InputError);
  EXPECT_THROW(robot.set_wheels(std::numeric_limits<double>::infinity(), 0), robocop::InputError);
  EXPECT_TRUE(r.fw.executed().wheels.empty());
}

TEST(LinkRobot, SensorsPingStatus) {
  Rig r;
  robocop::io::LinkRobot robot(r.wire);
  const auto s = robot.read_line_sensors();
  EXPECT_EQ(s, (robocop::LineSensorReadings{11, 222, 333, 444, 1023}));
  EXPECT_GE(robot.ping(), 0.0);
  const rp_status_t st = robot.status();
  EXPECT_EQ(st.frames_ok, 3u);
  EXPECT_EQ(st.crc_errors, 0u);
  EXPECT_TRUE(st.faults & RP_FAULT_FAILSAFE);  // no wheel command yet
  robot.set_wheels(0.1, 0.1);
  EXPECT_FALSE(robot.status().faults & RP_FAULT_FAILSAFE);
}

TEST(LinkRobot, LostAnswerIsRetriedAndFiresOnce) {
  Rig r;
  r.down.set_rates(1.0, 0.0);  // every answer lost ...
  int tries = 0;
  // ... for the first attempt only: restore the return path after one read.
  struct Restore : robocop::io::ByteLink {
    MemoryWire& w;
    LossyChannel& down;
    int& tries;
    Restore(MemoryWire& w_, LossyChannel& d, int& t) : w(w_), down(d), tries(t) {}
    void write(std::span<const std::uint8_t> b) override {
      if (++tries == 2) down.set_rates(0, 0);
      w.write(b);
    }
    std::size_t read(std::span<std::uint8_t> b, double t) override { return w.read(b, t); }
    double now_s() override { return w.now_s(); }
  } link(r.wire, r.down, tries);
  robocop::io::LinkRobot robot2(link);
  robot2.fire();
  EXPECT_EQ(tries, 2);
  EXPECT_EQ(r.fw.executed().fires, 1);
  EXPECT_EQ(robot2.stats().retries, 1u);
  EXPECT_EQ(robot2.stats().duplicates, 1u);
}

TEST(LinkRobot, DeadLinkThrowsAfterBoundedRetriesThenRecovers) {
  Rig r;
  robocop::io::LinkConfig cfg;
  cfg.max_attempts = 3;
  cfg.reply_timeout_s = 0.01;
  robocop::io::LinkRobot robot(r.wire, cfg);
  r.wire.drop_all_ = true;
  const double t0 = r.wire.now_s();
  EXPECT_THROW(robot.set_wheels(0.3, 0.3), robocop::io::LinkError);
  EXPECT_NEAR(r.wire.now_s() - t0, 0.03, 1e-9);  // 3 attempts x 10 ms
  EXPECT_EQ(robot.stats().retries, 2u);
  r.wire.drop_all_ = false;
  robot.set_wheels(0.4, 0.4);
  EXPECT_EQ(r.fw.wheels(), std::make_pair(400, 400));
}

TEST(LinkRobot, FailsafeStopsMotorsBefore300ms) {
  Rig r;
  robocop::io::LinkRobot robot(r.wire);
  robot.set_wheels(0.7, 0.7);
  const double t_last = r.wire.now_s();
  while (r.fw.wheels().first != 0) r.wire.advance(0.0001);
  const double latency = r.wire.now_s() - t_last;
  std::printf("fw_link failsafe: motors stopped %.1f ms after the last frame\n", latency * 1e3);
  EXPECT_LE(latency, 0.300);
  EXPECT_GE(latency, 0.290);
}

TEST(LinkRobot, KeepaliveHeartbeatHoldsOffFailsafe) {
  Rig r;
  robocop::io::LinkRobot robot(r.wire);
  robot.set_wheels(0.2, -0.2);
  for (int i = 0; i < 200; ++i) {  // 2 s idle, keepalive every 10 ms
    r.wire.advance(0.01);
    robot.keepalive();
  }
  EXPECT_EQ(r.fw.wheels(), std::make_pair(200, -200));
  EXPECT_GE(robot.stats().heartbeats, 18u);
  EXPECT_LE(robot.stats().heartbeats, 21u);
}

// 1 % of bytes corrupted or dropped in each direction: every executed
// command is one that was sent, in order, at most once; every acknowledged
// command was executed; the link recovers when the wire is clean again.
TEST(LinkRobot, LossyWireNeverExecutesAWrongCommand) {
  FakeFirmware fw;
  LossyChannel up(7, 0.005, 0.005), down(8, 0.005, 0.005);
  MemoryWire wire(fw, up, down);
  robocop::io::LinkConfig cfg;
  cfg.reply_timeout_s = 0.005;
  robocop::io::LinkRobot robot(wire, cfg);
  std::vector<std::pair<int, int>> sent;
  std::vector<bool> acked;
  int fires_sent = 0, fires_acked = 0, failures = 0;
  for (int i = 0; i < 3000; ++i) {
    const int l = (i * 37) % 2001 - 1000, rr = i % 1000;
    sent.emplace_back(l, rr);
    try {
      robot.set_wheels(l / 1000.0, rr / 1000.0);
      acked.push_back(true);
    } catch (const robocop::io::LinkError&) {
      acked.push_back(false);
      ++failures;
    }
    if (i % 50 == 0) {
      ++fires_sent;
      try {
        robot.fire();
        ++fires_acked;
      } catch (const robocop::io::LinkError&) {
        ++failures;
      }
    }
  }
  const auto ex = fw.executed();
  std::size_t j = 0;
  for (std::size_t k = 0; k < ex.wheels.size(); ++k) {
    while (j < sent.size() && sent[j] != ex.wheels[k]) {
      EXPECT_FALSE(acked[j]) << "acked command " << j << " was never executed";
      ++j;
    }
    ASSERT_LT(j, sent.size()) << "executed (" << ex.wheels[k].first << "," << ex.wheels[k].second
                              << ") was never sent (or executed twice / out of order)";
    ++j;
  }
  for (; j < sent.size(); ++j) EXPECT_FALSE(acked[j]);
  EXPECT_LE(ex.fires, fires_sent);
  EXPECT_GE(ex.fires, fires_acked);
  std::printf("lossy wire: %ld/%ld bytes dropped, %ld corrupted (up), %ld/%ld, %ld (down); "
              "%llu retries, %d failed calls of %zu\n",
              up.dropped, up.total, up.corrupted, down.dropped, down.total, down.corrupted,
              static_cast<unsigned long long>(robot.stats().retries), failures, sent.size() + fires_sent);
  up.set_rates(0, 0);
  down.set_rates(0, 0);
  for (int i = 0; i < 20; ++i) robot.set_wheels(0.001 * i, 0);
  EXPECT_EQ(fw.wheels(), std::make_pair(19, 0));
}
