// The tutorial's USART sample program (firmware/examples/usart_sample.c)
// under simavr answers exactly as the tutorial says and drives the LEDs.
#include <gtest/gtest.h>

#include <string>

#include "fil/avr_sim.h"

namespace {

constexpr std::uint16_t kPortc = 0x35, kDdrc = 0x34;  // ATmega16 data space

std::string ask(robocop::fil::AvrSim& avr, char c) {
  const std::uint8_t b = static_cast<std::uint8_t>(c);
  avr.uart_send(std::span<const std::uint8_t>(&b, 1));
  avr.run_until_s(avr.now_s() + 0.03);  // 32 characters at 19200 bit/s take 16.7 ms
  const auto out = avr.uart_take_output();
  return std::string(out.begin(), out.end());
}

}  // namespace

TEST(SampleProgram, AnswersAsInTheTutorial) {
  robocop::fil::AvrSim avr(ROBOCOP_FW_SAMPLE_ELF);
  EXPECT_EQ(avr.mcu(), "atmega16");
  EXPECT_EQ(avr.frequency_hz(), 16000000u);
  avr.run_until_s(0.001);
  EXPECT_EQ(avr.peek(kDdrc) & 0x0F, 0x0F);
  EXPECT_EQ(ask(avr, '1'), " <All LEDs are now switched on>");
  EXPECT_EQ(avr.peek(kPortc) & 0x0F, 0x00);  // LEDs are active low
  EXPECT_EQ(ask(avr, '0'), " <All LEDs are now switched off>");
  EXPECT_EQ(avr.peek(kPortc) & 0x0F, 0x0F);
  EXPECT_EQ(ask(avr, 'a'), " <Hi>");
  EXPECT_EQ(ask(avr, 'A'), " <Hi>");
  EXPECT_EQ(ask(avr, 'b'), " <Bye>");
  EXPECT_EQ(ask(avr, 'B'), " <Bye>");
  EXPECT_EQ(ask(avr, 'x'), "");
  EXPECT_EQ(ask(avr, '\n'), "");
  EXPECT_EQ(ask(avr, '1'), " <All LEDs are now switched on>");
}

TEST(SampleProgram, BytesSentBeforeBootAreNotLost) {
  robocop::fil::AvrSim avr(ROBOCOP_FW_SAMPLE_ELF);
  const std::uint8_t msg[] = {'a', 'b'};
  avr.uart_send(msg);  // queued until the firmware enables its receiver
  avr.run_until_s(0.03);
  const auto out = avr.uart_take_output();
  EXPECT_EQ(std::string(out.begin(), out.end()), " <Hi> <Bye>");
}
