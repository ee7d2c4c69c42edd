// The robot firmware in the loop: PWM duty vs command, failsafe latency,
// receive overflow, a scripted run, determinism and bad ELFs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/errors.h"
#include "fil/firmware_actuation.h"
#include "fil/robot_pins.h"
#include "fil/simavr_link.h"

namespace {

using robocop::LineSensorReadings;
using robocop::robot::Command;
using robocop::fil::FirmwareActuation;

Command cmd(double l, double r, bool fire = false) {
  Command c;
  c.left = l;
  c.right = r;
  c.fire = fire;
  return c;
}

}  // namespace

TEST(FirmwareActuation, PwmDutyWithinOnePercentOfCommand) {
  FirmwareActuation fa(ROBOCOP_FW_ELF_ATMEGA16);
  const LineSensorReadings s{};
  double t = 0.0, worst = 0.0;
  const double values[] = {0.0, 0.001, 0.01, 0.05, 0.1, 0.25, 0.333, 0.5, 0.666, 0.75, 0.9, 0.99, 0.999, 1.0};
  for (double v : values) {
    for (double sign : {1.0, -1.0}) {
      const double l = sign * v, r = -sign * (1.0 - v);
      fa.command(cmd(l, r), t);
      const auto o = fa.advance(t + 0.01, s);
      EXPECT_NEAR(o.left, l, 0.01) << "command " << l;
      EXPECT_NEAR(o.right, r, 0.01) << "command " << r;
      worst = std::max({worst, std::abs(o.left - l), std::abs(o.right - r)});
      t += 1.0 / 60.0;
    }
  }
  std::printf("PWM duty: worst |measured - command| = %.5f over %zu commands\n", worst, 2 * std::size(values) * 2);
  RecordProperty("worst_duty_error", std::to_string(worst));
}

TEST(FirmwareActuation, FailsafeStopsMotorsWithin300msOfLastFrame) {
  FirmwareActuation fa(ROBOCOP_FW_ELF_ATMEGA16);
  const LineSensorReadings s{};
  std::uint64_t stop_cycle = 0;
  fa.avr().on_pin(robocop::fil::kLeftIn1.port, robocop::fil::kLeftIn1.bit, [&](std::uint64_t c, bool v) {
    if (!v && stop_cycle == 0) stop_cycle = c;
  });
  double t = 0.0;
  for (int i = 0; i < 30; ++i, t += 1.0 / 120) {  // 250 ms of normal driving
    fa.command(cmd(0.6, 0.6), t);
    fa.advance(t + 1.0 / 240, s);
  }
  ASSERT_NEAR(fa.left_duty(), 0.6, 0.01);
  fa.sever_link(true);
  const std::uint64_t last_frame = fa.avr().uart_last_input_cycle();
  const double f = fa.avr().frequency_hz();
  // Still driving at 290 ms after the last frame ...
  fa.advance(static_cast<double>(last_frame) / f + 0.290, s);
  EXPECT_NEAR(fa.left_duty(), 0.6, 0.01);
  EXPECT_EQ(stop_cycle, 0u);
  // ... stopped by 300 ms.
  fa.advance(static_cast<double>(last_frame) / f + 0.300, s);
  EXPECT_EQ(fa.left_duty(), 0.0);
  EXPECT_EQ(fa.right_duty(), 0.0);
  ASSERT_GT(stop_cycle, last_frame);
  const double latency = static_cast<double>(stop_cycle - last_frame) / f;
  std::printf("failsafe: motors stopped %.3f ms after the last frame's last byte entered the UART\n",
              latency * 1e3);
  EXPECT_LE(latency, 0.300);
  EXPECT_TRUE(fa.avr().pin_level(robocop::fil::kFailsafeLed.port, robocop::fil::kFailsafeLed.bit));
  // The link comes back: the next command drives again and clears the fault.
  fa.sever_link(false);
  t = fa.avr().now_s();
  EXPECT_TRUE(fa.robot().status().faults & RP_FAULT_FAILSAFE);
  fa.command(cmd(-0.3, 0.2), t);
  fa.advance(t + 0.01, s);
  EXPECT_NEAR(fa.left_duty(), -0.3, 0.01);
  EXPECT_FALSE(fa.robot().status().faults & RP_FAULT_FAILSAFE);
}

TEST(FirmwareActuation, ReceiveOverflowIsCountedAndFirmwareKeepsWorking) {
  robocop::fil::AvrSim avr(ROBOCOP_FW_ELF_ATMEGA16);
  robocop::fil::SimavrLink link(avr);
  robocop::io::LinkRobot robot(link);
  robot.ping();
  EXPECT_EQ(robot.status().rx_overruns, 0u);
  // 40 READ_SENSORS requests back to back: each 7-byte request is answered
  // by a 17-byte SENSORS frame sent with busy-waiting, so requests pile up
  // faster than the main loop drains the 32-byte receive ring.
  std::vector<std::uint8_t> flood;
  for (int i = 0; i < 40; ++i) {
    rp_msg_t m{};
    m.type = RP_T_READ_SENSORS;
    std::uint8_t f[RP_MAX_WIRE];
    const std::size_t n = rp_msg_encode(static_cast<std::uint8_t>(200 + i), &m, f, sizeof f);
    flood.insert(flood.end(), f, f + n);
  }
  link.write(flood);
  avr.run_until_s(avr.now_s() + 0.1);
  avr.uart_take_output();
  const rp_status_t st = robot.status();
  std::printf("overflow: %u bytes lost, %u frames ok, %u CRC errors, %u format errors\n", st.rx_overruns,
              st.frames_ok, st.crc_errors, st.format_errors);
  EXPECT_GT(st.rx_overruns, 0u);
  EXPECT_TRUE(st.faults & RP_FAULT_RX_OVERRUN);
  EXPECT_GE(robot.ping(), 0.0);
  robot.set_wheels(0.5, -0.5);
  EXPECT_EQ(robot.read_line_sensors(), (LineSensorReadings{0, 0, 0, 0, 0}));
}

namespace {

struct Tick {
  double left, right;
  bool fire;
  LineSensorReadings reported;
};

// 3 s at 120 Hz physics, the controller deciding every 4th tick (30 Hz).
std::vector<Tick> scripted_run(FirmwareActuation& fa, std::uint64_t* end_cycle) {
  std::vector<Tick> out;
  for (int k = 0; k < 360; ++k) {
    const double t = k / 120.0;
    LineSensorReadings analog;
    for (int i = 0; i < 5; ++i) analog[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>((k * 7 + i * 200) % 1024);
    if (k % 4 == 0) {
      const double l = std::sin(t * 2.0), r = std::cos(t * 3.0) * 0.8;
      fa.command(cmd(l, r, k == 120), t);
    }
    const auto o = fa.advance(t + 1.0 / 120, analog);
    out.push_back({o.left, o.right, o.fire, fa.reported_sensors()});
  }
  *end_cycle = fa.avr().cycle();
  return out;
}

}  // namespace

TEST(FirmwareActuation, ScriptedRunDrivesWheelsFiresOnceAndReportsSensors) {
  FirmwareActuation fa(ROBOCOP_FW_ELF_ATMEGA16);
  std::uint64_t end = 0;
  const auto ticks = scripted_run(fa, &end);
  int fires = 0;
  for (int k = 0; k < 360; ++k) {
    const double t_cmd = (k - k % 4) / 120.0;
    EXPECT_NEAR(ticks[static_cast<std::size_t>(k)].left, std::sin(t_cmd * 2.0), 0.01) << "tick " << k;
    EXPECT_NEAR(ticks[static_cast<std::size_t>(k)].right, std::cos(t_cmd * 3.0) * 0.8, 0.01) << "tick " << k;
    fires += ticks[static_cast<std::size_t>(k)].fire;
    if (ticks[static_cast<std::size_t>(k)].fire) {
      EXPECT_EQ(k, 120);
    }
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(ticks[static_cast<std::size_t>(k)].reported[static_cast<std::size_t>(i)], (k * 7 + i * 200) % 1024)
          << "tick " << k << " sensor " << i;
    }
  }
  EXPECT_EQ(fires, 1);
  EXPECT_EQ(fa.shots(), 1);
  EXPECT_EQ(fa.robot().stats().retries, 0u);
  EXPECT_EQ(fa.robot().stats().failures, 0u);
  EXPECT_LT(fa.avr().now_s(), 3.0 + 0.01);  // the AVR never runs far ahead
}

TEST(FirmwareActuation, SameInputsSameRunBitForBit) {
  FirmwareActuation a(ROBOCOP_FW_ELF_ATMEGA16), b(ROBOCOP_FW_ELF_ATMEGA16);
  std::uint64_t ea = 0, eb = 0;
  const auto ra = scripted_run(a, &ea);
  const auto rb = scripted_run(b, &eb);
  EXPECT_EQ(ea, eb);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(ra[k].left, rb[k].left);
    EXPECT_EQ(ra[k].right, rb[k].right);
    EXPECT_EQ(ra[k].fire, rb[k].fire);
    EXPECT_EQ(ra[k].reported, rb[k].reported);
  }
}

TEST(FirmwareActuation, Atmega32BuildRunsToo) {
  FirmwareActuation fa(ROBOCOP_FW_ELF_ATMEGA32);
  EXPECT_EQ(fa.avr().mcu(), "atmega32");
  fa.command(cmd(0.5, -0.75), 0.0);
  const auto o = fa.advance(0.01, {100, 200, 300, 400, 500});
  EXPECT_NEAR(o.left, 0.5, 0.01);
  EXPECT_NEAR(o.right, -0.75, 0.01);
  EXPECT_EQ(fa.reported_sensors(), (LineSensorReadings{100, 200, 300, 400, 500}));
}

TEST(FirmwareActuation, FactoryRejectsMissingOrInvalidElf) {
  EXPECT_THROW(robocop::fil::make_firmware_actuation("/nonexistent/fw.elf"), robocop::InputError);
  const std::string txt = testing::TempDir() + "not_an_elf.elf";
  std::ofstream(txt) << "hello, this is not an ELF file at all";
  EXPECT_THROW(robocop::fil::make_firmware_actuation(txt), robocop::InputError);
  EXPECT_THROW(robocop::fil::make_firmware_actuation("/proc/self/exe"), robocop::InputError);  // x86-64
  auto a = robocop::fil::make_firmware_actuation(ROBOCOP_FW_ELF_ATMEGA16);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->name(), "firmware:robocop_fw_atmega16.elf");
}
