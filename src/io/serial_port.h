// A serial port (or pseudo-terminal) in raw mode as an io::ByteLink.
//
// The port is opened non-blocking, 8N1, no flow control, no echo and no line
// discipline (cfmakeraw), at one of the standard termios rates (50 ..
// 4000000 bit/s; anything else is an InputError naming the rate). read()
// waits with poll() for at most its timeout; now_s() is steady_clock.
// Unplugging (EIO/ENXIO/ENODEV/POLLHUP, as a USB adapter or a closed pty
// master does) closes the descriptor; every later call first tries to open
// the same path again, so the link comes back when the device reappears.
// While it is gone, read() waits out its timeout and returns 0 and write()
// throws std::runtime_error. The port is locked with flock(LOCK_EX) while
// open, as other serial tools do: a port another program holds locked is
// busy. A path that cannot be opened at construction (missing, busy, not a
// terminal) is an InputError naming it.
#pragma once

#include <string>

#include "io/byte_link.h"

namespace robocop::io {

class SerialPort final : public ByteLink {
public:
  SerialPort(std::string path, int baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> buf, double timeout_s) override;
  double now_s() override;

  bool is_open() const { return fd_ >= 0; }
  int reopen_count() const { return reopens_; }
  const std::string& path() const { return path_; }

  // True for the rates termios can set (the B* constants).
  static bool is_standard_baud(int baud);

private:
  bool open_port(std::string* error);
  void close_port();
  bool ensure_open();

  std::string path_;
  int baud_;
  int fd_ = -1;
  int reopens_ = 0;
};

}  // namespace robocop::io
