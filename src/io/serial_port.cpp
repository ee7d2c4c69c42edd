// termios serial port, see serial_port.h.
#include "io/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/file.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "common/errors.h"

namespace robocop::io {
namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 50: return B50;
    case 75: return B75;
    case 110: return B110;
    case 134: return B134;
    case 150: return B150;
    case 200: return B200;
    case 300: return B300;
    case 600: return B600;
    case 1200: return B1200;
    case 1800: return B1800;
    case 2400: return B2400;
    case 4800: return B4800;
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1152000: return B1152000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    case 2500000: return B2500000;
    case 3000000: return B3000000;
    case 3500000: return B3500000;
    case 4000000: return B4000000;
    default: return B0;
  }
}

bool unplugged(int err) { return err == EIO || err == ENXIO || err == ENODEV || err == EBADF; }

}  // namespace

bool SerialPort::is_standard_baud(int baud) { return speed_of(baud) != B0; }

SerialPort::SerialPort(std::string path, int baud) : path_(std::move(path)), baud_(baud) {
  if (!is_standard_baud(baud)) {
    throw InputError("serial baud rate " + std::to_string(baud) +
                     " is not a standard rate (e.g. 9600, 19200, 38400, 57600, 115200)");
  }
  std::string error;
  if (!open_port(&error)) throw InputError("serial port '" + path_ + "': " + error);
}

SerialPort::~SerialPort() { close_port(); }

bool SerialPort::open_port(std::string* error) {
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (error) *error = std::strerror(errno);
    return false;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (error) *error = "busy: another program holds it (close it, or find it with: fuser " + path_ + ")";
    ::close(fd);
    return false;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    if (error) *error = std::string("not a terminal: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed_of(baud_));
  ::cfsetospeed(&tio, speed_of(baud_));
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    if (error) *error = std::string("cannot configure: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  ::tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return true;
}

void SerialPort::close_port() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool SerialPort::ensure_open() {
  if (fd_ >= 0) return true;
  if (!open_port(nullptr)) return false;
  ++reopens_;
  return true;
}

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  if (!ensure_open()) throw std::runtime_error("serial port '" + path_ + "' is unplugged");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
      continue;
    }
    const int err = errno;
    close_port();
    throw std::runtime_error("serial port '" + path_ + "': write failed: " +
                             (unplugged(err) ? "device gone" : std::strerror(err)));
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> buf, double timeout_s) {
  const auto start = std::chrono::steady_clock::now();
  const auto budget = std::chrono::duration<double>(std::max(0.0, timeout_s));
  if (!ensure_open()) {
    // Wait out the timeout (in short naps, trying to reopen) instead of spinning.
    while (std::chrono::steady_clock::now() - start < budget) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (ensure_open()) break;
    }
    if (fd_ < 0) return 0;
  }
  for (;;) {
    const double left_s = budget.count() - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int ms = static_cast<int>(std::ceil(std::clamp(left_s, 0.0, 3600.0) * 1000.0));
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return 0;
    if (p.revents & POLLIN) {
      const ssize_t n = ::read(fd_, buf.data(), buf.size());
      if (n > 0) return static_cast<std::size_t>(n);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n < 0 && !unplugged(errno)) throw std::runtime_error("serial port '" + path_ + "': " + std::strerror(errno));
    }
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL) || (p.revents & POLLIN)) {
      close_port();  // unplugged: the next call tries to reopen
      const double rest_s = budget.count() - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (rest_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(rest_s, 0.01)));
      return 0;
    }
  }
}

double SerialPort::now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace robocop::io
