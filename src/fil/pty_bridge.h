// A pseudo-terminal wired to the USART of an AvrSim, so that any serial
// tool (picocom, socat, `robocop serial`) can talk to simulated firmware.
//
// The constructor opens a pty pair and keeps the slave end open itself, in
// raw mode (no echo, no line editing), so that clients may come and go
// without the master reporting a hang-up and nothing is echoed back into the
// firmware. pump() moves whatever bytes are waiting: from the terminal into
// the AVR's receive queue, and from the AVR's transmitter to the terminal.
// It never blocks. Throws std::runtime_error if no pty can be opened.
#pragma once

#include <string>

#include "fil/avr_sim.h"

namespace robocop::fil {

class PtyBridge {
public:
  PtyBridge();
  ~PtyBridge();
  PtyBridge(const PtyBridge&) = delete;
  PtyBridge& operator=(const PtyBridge&) = delete;

  const std::string& slave_path() const { return slave_path_; }
  // Returns the number of bytes moved (both directions).
  std::size_t pump(AvrSim& avr);

private:
  int master_ = -1;
  int slave_ = -1;
  std::string slave_path_;
};

}  // namespace robocop::fil
