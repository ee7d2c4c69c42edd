// A bidirectional byte stream with its own clock: the transport under the
// wire protocol (a serial port, a pseudo-terminal, or the USART of an AVR
// running under simavr).
//
// read() waits at most timeout_s on the link's clock for at least one byte
// and returns how many it stored (0 on timeout); it never blocks longer.
// now_s() is that clock: wall time (steady_clock) for a real port, simulated
// time for the simavr bridge, so protocol logic above never reads a clock of
// its own. write() either queues all bytes or throws std::runtime_error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace robocop::io {

class ByteLink {
public:
  virtual ~ByteLink() = default;
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  virtual std::size_t read(std::span<std::uint8_t> buf, double timeout_s) = 0;
  virtual double now_s() = 0;
};

}  // namespace robocop::io
