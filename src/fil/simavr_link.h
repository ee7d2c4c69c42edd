// io::ByteLink over the USART of a firmware running in an AvrSim.
//
// write() queues bytes for the AVR's receiver; read() runs the AVR forward
// in steps of step_s of simulated time until it has transmitted something or
// the timeout has passed, so a caller waiting for an answer advances the
// simulation exactly as long as the answer takes. now_s() is the AVR's
// simulated time.
#pragma once

#include "fil/avr_sim.h"
#include "io/byte_link.h"

namespace robocop::fil {

class SimavrLink final : public io::ByteLink {
public:
  explicit SimavrLink(AvrSim& avr, double step_s = 50e-6) : avr_(avr), step_s_(step_s) {}

  void write(std::span<const std::uint8_t> bytes) override { avr_.uart_send(bytes); }
  std::size_t read(std::span<std::uint8_t> buf, double timeout_s) override;
  double now_s() override { return avr_.now_s(); }

private:
  AvrSim& avr_;
  double step_s_;
  std::vector<std::uint8_t> pending_;
};

}  // namespace robocop::fil
