// SerialPort + LinkRobot over a real pseudo-terminal pair. A thread on the
// master side runs the firmware's protocol handler (fw_link.c built for the
// host) behind a channel that corrupts or drops 1 % of the bytes each way.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "common/errors.h"
#include "fake_firmware.h"
#include "io/link_robot.h"
#include "io/serial_port.h"

namespace {

using robocop::test::FakeFirmware;
using robocop::test::LossyChannel;

std::uint16_t wall_ms() {
  using namespace std::chrono;
  return static_cast<std::uint16_t>(duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count());
}

// The robot end of the pty: master fd, lossy both ways.
class PtyRobot {
public:
  PtyRobot(int master, double p_drop, double p_corrupt)
      : up_(11, p_drop, p_corrupt), down_(12, p_drop, p_corrupt), master_(master) {
    thread_ = std::thread([this] { run(); });
  }
  ~PtyRobot() { stop(); }
  void stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
  }
  void clean() { clean_ = true; }
  FakeFirmware fw;
  LossyChannel up_, down_;

private:
  void run() {
    std::uint8_t buf[256];
    while (running_) {
      pollfd p{master_, POLLIN, 0};
      if (::poll(&p, 1, 1) > 0 && (p.revents & POLLIN)) {
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n > 0) {
          std::vector<std::uint8_t> in(buf, buf + n);
          if (!clean_) in = up_.pass(in);
          for (std::uint8_t b : in) fw.rx(b, wall_ms());
        }
      }
      fw.poll(wall_ms());
      auto out = fw.take_tx();
      if (!out.empty()) {
        if (!clean_) out = down_.pass(out);
        if (!out.empty() && ::write(master_, out.data(), out.size()) < 0) return;
      }
    }
  }
  int master_;
  std::atomic<bool> running_{true};
  std::atomic<bool> clean_{false};
  std::thread thread_;
};

struct Pty {
  int master = -1;
  std::string slave_path;
  Pty() {
    int slave = -1;
    char name[128] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
    slave_path = name;
    ::close(slave);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
};

}  // namespace

TEST(SerialPort, RejectsBadBaudAndMissingPath) {
  EXPECT_THROW(robocop::io::SerialPort("/dev/null", 12345), robocop::InputError);
  EXPECT_THROW(robocop::io::SerialPort("/nonexistent/tty", 9600), robocop::InputError);
  EXPECT_THROW(robocop::io::SerialPort("/dev/null", 9600), robocop::InputError);  // not a tty
  EXPECT_TRUE(robocop::io::SerialPort::is_standard_baud(115200));
  EXPECT_FALSE(robocop::io::SerialPort::is_standard_baud(250000));
}

TEST(SerialPort, RawBytesBothWaysAndTimeout) {
  Pty pty;
  robocop::io::SerialPort port(pty.slave_path, 115200);
  const std::vector<std::uint8_t> all = [] {
    std::vector<std::uint8_t> v;
    for (int i = 0; i < 256; ++i) v.push_back(static_cast<std::uint8_t>(i));
    return v;
  }();
  port.write(all);  // every byte value, including 0x00, \r, \n, XON/XOFF, ^C
  std::vector<std::uint8_t> got;
  std::uint8_t buf[512];
  for (int k = 0; k < 50 && got.size() < all.size(); ++k) {
    pollfd p{pty.master, POLLIN, 0};
    if (::poll(&p, 1, 20) > 0) {
      const ssize_t n = ::read(pty.master, buf, sizeof buf);
      if (n > 0) got.insert(got.end(), buf, buf + n);
    }
  }
  EXPECT_EQ(got, all);
  ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
  got.clear();
  for (int k = 0; k < 50 && got.size() < all.size(); ++k) {
    const std::size_t n = port.read(buf, 0.02);
    got.insert(got.end(), buf, buf + n);
  }
  EXPECT_EQ(got, all);
  const double t0 = port.now_s();
  EXPECT_EQ(port.read(buf, 0.05), 0u);
  const double waited = port.now_s() - t0;
  EXPECT_GE(waited, 0.049);
  EXPECT_LT(waited, 0.5);  // generous: the machine may be busy
}

TEST(SerialPort, LinkRobotOverLossyPtyNeverExecutesAWrongCommand) {
  Pty pty;
  robocop::io::SerialPort port(pty.slave_path, 115200);
  PtyRobot robot_end(pty.master, 0.005, 0.005);
  robocop::io::LinkConfig cfg;
  cfg.reply_timeout_s = 0.01;
  robocop::io::LinkRobot robot(port, cfg);
  std::vector<std::pair<int, int>> sent;
  std::vector<bool> acked;
  int failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 1500; ++i) {
    const int l = (i * 37) % 2001 - 1000, r = i % 1000;
    sent.emplace_back(l, r);
    try {
      robot.set_wheels(l / 1000.0, r / 1000.0);
      acked.push_back(true);
    } catch (const robocop::io::LinkError&) {
      acked.push_back(false);
      ++failures;
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  robot_end.clean();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (int i = 0; i < 10; ++i) robot.set_wheels(0.01 * i, -0.01 * i);
  const auto ex = robot_end.fw.executed();
  robot_end.stop();
  EXPECT_EQ(ex.wheels.back(), std::make_pair(90, -90));
  std::size_t j = 0;
  const std::size_t lossy_executed = ex.wheels.size() - 10;
  std::size_t executed_acked = 0;
  for (std::size_t k = 0; k < lossy_executed; ++k) {
    while (j < sent.size() && sent[j] != ex.wheels[k]) {
      EXPECT_FALSE(acked[j]) << "acked command " << j << " was never executed";
      ++j;
    }
    ASSERT_LT(j, sent.size()) << "executed (" << ex.wheels[k].first << "," << ex.wheels[k].second
                              << ") was never sent (or twice / out of order)";
    executed_acked += acked[j];
    ++j;
  }
  for (; j < sent.size(); ++j) EXPECT_FALSE(acked[j]);
  std::printf("pty, 1%% bytes bad: up %ld dropped + %ld corrupted of %ld, down %ld + %ld of %ld; "
              "%zu commands, %zu executed, %d failed after 4 attempts, %llu retries, %llu bad frames, "
              "%.2f s, %d failsafe stops (host stalled > 298 ms)\n",
              robot_end.up_.dropped, robot_end.up_.corrupted, robot_end.up_.total, robot_end.down_.dropped,
              robot_end.down_.corrupted, robot_end.down_.total, sent.size(), lossy_executed, failures,
              static_cast<unsigned long long>(robot.stats().retries),
              static_cast<unsigned long long>(robot.stats().bad_frames), secs, ex.failsafe_stops);
  // Failed calls only cost time (no wrong command, checked above); bound them
  // loosely because a busy machine can delay the robot thread past 10 ms.
  EXPECT_LT(failures, 75);
}

TEST(SerialPort, UnplugIsDetected) {
  auto pty = std::make_unique<Pty>();
  robocop::io::SerialPort port(pty->slave_path, 9600);
  ::close(pty->master);
  pty->master = -1;
  std::uint8_t buf[8];
  EXPECT_EQ(port.read(buf, 0.05), 0u);
  EXPECT_FALSE(port.is_open());
  const std::uint8_t b[1] = {1};
  EXPECT_THROW(port.write(b), std::runtime_error);
}

#ifdef ROBOCOP_SOCAT
namespace {
pid_t start_socat(const std::string& a, const std::string& b) {
  const std::string sa = "pty,raw,echo=0,link=" + a, sb = "pty,raw,echo=0,link=" + b;
  const char* argv[] = {ROBOCOP_SOCAT, sa.c_str(), sb.c_str(), nullptr};
  pid_t pid = -1;
  if (::posix_spawn(&pid, ROBOCOP_SOCAT, nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0) return -1;
  for (int i = 0; i < 200 && !(std::filesystem::exists(a) && std::filesystem::exists(b)); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return pid;
}
void stop_socat(pid_t pid) {
  ::kill(pid, SIGTERM);
  int st = 0;
  ::waitpid(pid, &st, 0);
}
}  // namespace

// A device that disappears and comes back under the same path (socat's pty
// links stand in for a USB adapter being unplugged and plugged in again).
TEST(SerialPort, ReopensAfterReplug) {
  const auto dir = std::filesystem::temp_directory_path() / ("robocop_replug_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a").string(), b = (dir / "b").string();
  pid_t pid = start_socat(a, b);
  ASSERT_GT(pid, 0);
  robocop::io::SerialPort host(a, 19200);
  {
    robocop::io::SerialPort peer(b, 19200);
    const std::uint8_t msg[3] = {'h', 'i', 0};
    host.write(msg);
    std::uint8_t buf[8];
    std::size_t got = 0;
    for (int i = 0; i < 20 && got < 3; ++i) got += peer.read(std::span(buf + got, 8 - got), 0.05);
    EXPECT_EQ(got, 3u);
  }
  stop_socat(pid);
  std::uint8_t buf[8];
  for (int i = 0; i < 5 && host.is_open(); ++i) host.read(buf, 0.02);
  EXPECT_FALSE(host.is_open());
  pid = start_socat(a, b);
  ASSERT_GT(pid, 0);
  robocop::io::SerialPort peer(b, 19200);
  const std::uint8_t msg[2] = {'o', 'k'};
  host.write(msg);  // reopens a
  EXPECT_EQ(host.reopen_count(), 1);
  std::size_t got = 0;
  for (int i = 0; i < 20 && got < 2; ++i) got += peer.read(std::span(buf + got, 8 - got), 0.05);
  EXPECT_EQ(got, 2u);
  EXPECT_EQ(buf[0], 'o');
  stop_socat(pid);
  std::filesystem::remove_all(dir);
}
#endif
