// The tutorial's sample program on a pseudo-terminal, driven through the
// host SerialPort exactly as `robocop fw-sim ... --pty` serves it.
#include <gtest/gtest.h>

#include <string>

#include "fil/pty_bridge.h"
#include "io/serial_port.h"

TEST(PtyBridge, SampleProgramAnswersOverAPty) {
  robocop::fil::AvrSim avr(ROBOCOP_FW_SAMPLE_ELF);
  robocop::fil::PtyBridge pty;
  ASSERT_FALSE(pty.slave_path().empty());
  robocop::io::SerialPort port(pty.slave_path(), 19200);
  auto exchange = [&](const std::string& send) {
    port.write(std::span(reinterpret_cast<const std::uint8_t*>(send.data()), send.size()));
    std::string got;
    std::uint8_t buf[128];
    for (int ms = 0; ms < 60; ++ms) {  // 60 ms of simulated time, 1 ms slices
      avr.run_until_s(avr.now_s() + 0.001);
      pty.pump(avr);
      const std::size_t n = port.read(buf, ms == 0 ? 0.01 : 0.0);
      got.append(reinterpret_cast<const char*>(buf), n);
    }
    return got;
  };
  EXPECT_EQ(exchange("1"), " <All LEDs are now switched on>");
  EXPECT_EQ(exchange("b"), " <Bye>");
  EXPECT_EQ(exchange("0A"), " <All LEDs are now switched off> <Hi>");
}
