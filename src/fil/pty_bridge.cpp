// pty <-> simulated USART, see pty_bridge.h.
#include "fil/pty_bridge.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace robocop::fil {

PtyBridge::PtyBridge() {
  char name[256] = {};
  if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) {
    throw std::runtime_error(std::string("cannot open a pseudo-terminal: ") + std::strerror(errno));
  }
  slave_path_ = name;
  termios tio{};
  ::tcgetattr(slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_, TCSANOW, &tio);
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
  ::fcntl(slave_, F_SETFD, FD_CLOEXEC);
}

PtyBridge::~PtyBridge() {
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
}

std::size_t PtyBridge::pump(AvrSim& avr) {
  std::size_t moved = 0;
  std::uint8_t buf[512];
  for (;;) {
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n <= 0) break;
    avr.uart_send(std::span<const std::uint8_t>(buf, static_cast<std::size_t>(n)));
    moved += static_cast<std::size_t>(n);
  }
  const auto out = avr.uart_take_output();
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::write(master_, out.data() + done, out.size() - done);
    if (n <= 0) break;  // terminal buffer full: drop, as a UART with no reader would
    done += static_cast<std::size_t>(n);
  }
  return moved + done;
}

}  // namespace robocop::fil
