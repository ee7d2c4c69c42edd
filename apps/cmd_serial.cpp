// `robocop serial`: talk to the AVR over a serial port (or a pty from
// `robocop fw-sim --pty`).
//
//   robocop serial --port P [--baud B] send CHAR [--wait S]   the tutorial's one-character PC program
//   robocop serial --port P [--baud B] ping [--count N]        protocol round trip + firmware status
//   robocop serial --port P [--baud B] console                 raw terminal (Ctrl-] quits)
//
// --baud defaults to 19200 (the tutorial sample's USARTInit(51)) for send and
// console and to 115200 for ping (the robot firmware). A bad port, baud or
// character exits 2; a robot that does not answer exits 1.
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "common/errors.h"
#include "io/link_robot.h"
#include "io/serial_port.h"

namespace robocop::cli {

namespace {

struct SerialArgs {
  std::string port;
  int baud = 0;
  std::string character;
  double wait_s = 0.3;
  int count = 3;
};

int baud_or(const SerialArgs& a, int fallback) { return a.baud > 0 ? a.baud : fallback; }

void print_bytes(const std::uint8_t* p, std::size_t n) {
  std::fwrite(p, 1, n, stdout);
  std::fflush(stdout);
}

void run_send(const SerialArgs& a) {
  if (a.character.size() != 1) {
    throw InputError("send: expected exactly one character, got '" + a.character + "' (" +
                     std::to_string(a.character.size()) + " bytes)");
  }
  io::SerialPort port(a.port, baud_or(a, 19200));
  const std::uint8_t c = static_cast<std::uint8_t>(a.character[0]);
  port.write(std::span<const std::uint8_t>(&c, 1));
  // Print what the board answers until it has been quiet for --wait seconds.
  std::uint8_t buf[256];
  bool any = false;
  for (;;) {
    const std::size_t n = port.read(buf, a.wait_s);
    if (n == 0) break;
    print_bytes(buf, n);
    any = true;
  }
  if (any) std::printf("\n");
}

void run_ping(const SerialArgs& a) {
  io::SerialPort port(a.port, baud_or(a, 115200));
  io::LinkConfig cfg;
  cfg.reply_timeout_s = 0.1;
  io::LinkRobot robot(port, cfg);
  for (int i = 0; i < a.count; ++i) {
    const double rtt = robot.ping();
    std::printf("pong from %s: %.2f ms\n", a.port.c_str(), rtt * 1e3);
  }
  const rp_status_t st = robot.status();
  std::printf("status: faults 0x%02x%s%s, frames ok %u, CRC errors %u, format errors %u, rx overruns %u\n",
              st.faults, (st.faults & RP_FAULT_FAILSAFE) ? " (failsafe: motors stopped)" : "",
              (st.faults & RP_FAULT_RX_OVERRUN) ? " (receive overflow)" : "", st.frames_ok, st.crc_errors,
              st.format_errors, st.rx_overruns);
  const auto s = robot.read_line_sensors();
  std::printf("line sensors: %u %u %u %u %u\n", s[0], s[1], s[2], s[3], s[4]);
  std::printf("link: %llu retries\n", static_cast<unsigned long long>(robot.stats().retries));
}

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void run_console(const SerialArgs& a) {
  io::SerialPort port(a.port, baud_or(a, 19200));
  const bool tty = ::isatty(STDIN_FILENO) != 0;
  termios saved{};
  if (tty) {
    ::tcgetattr(STDIN_FILENO, &saved);
    termios raw = saved;
    ::cfmakeraw(&raw);
    raw.c_oflag |= OPOST | ONLCR;
    ::tcsetattr(STDIN_FILENO, TCSANOW, &raw);
    std::fprintf(stderr, "connected to %s at %d bit/s; Ctrl-] quits\r\n", a.port.c_str(), baud_or(a, 19200));
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  bool stdin_open = true;
  double quiet_since = -1.0;
  std::uint8_t buf[256];
  while (!g_stop) {
    if (stdin_open) {
      pollfd p{STDIN_FILENO, POLLIN, 0};
      if (::poll(&p, 1, 0) > 0) {
        const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
        if (n <= 0) {
          stdin_open = false;
          quiet_since = port.now_s();
        } else {
          bool quit = false;
          std::size_t len = static_cast<std::size_t>(n);
          for (std::size_t i = 0; i < len; ++i) {
            if (tty && buf[i] == 0x1D) {
              quit = true;
              len = i;
            }
          }
          if (len) port.write(std::span<const std::uint8_t>(buf, len));
          if (quit) break;
        }
      }
    }
    const std::size_t n = port.read(buf, 0.01);
    if (n) {
      print_bytes(buf, n);
      if (!stdin_open) quiet_since = port.now_s();
    }
    // Piped input: leave once the board has been quiet for --wait after EOF.
    if (!stdin_open && port.now_s() - quiet_since > a.wait_s) break;
  }
  if (tty) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved);
  std::printf("\n");
}

}  // namespace

void add_serial_command(CLI::App& root, int& exit_code) {
  auto args = std::make_shared<SerialArgs>();
  CLI::App* cmd = root.add_subcommand(
      "serial",
      "Talk to the AVR over a serial port or pseudo-terminal (docs/protocol.md).\n"
      "  robocop serial --port /dev/ttyUSB0 send 1     send one character (the tutorial's PC program)\n"
      "  robocop serial --port /dev/pts/5 ping         protocol ping, firmware status and line sensors\n"
      "  robocop serial --port /dev/pts/5 console      type to the board, see its answers (Ctrl-] quits)");
  cmd->add_option("--port", args->port, "Serial device or pty path, e.g. /dev/ttyUSB0")->required();
  cmd->add_option("--baud", args->baud,
                  "Bit rate, a standard termios rate (default 19200 for send/console, 115200 for ping)")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            int baud = 0;
            try {
              baud = std::stoi(v);
            } catch (const std::exception&) {
            }
            return io::SerialPort::is_standard_baud(baud) ? std::string()
                                                          : "got '" + v + "', expected a standard rate such as 9600, "
                                                                          "19200, 57600 or 115200";
          },
          "BAUD"));
  cmd->require_subcommand(1);
  CLI::App* send = cmd->add_subcommand("send", "Send one character and print what comes back");
  send->add_option("CHAR", args->character, "The character to send, e.g. 1, 0, a, b")->required();
  send->add_option("--wait", args->wait_s, "Stop printing after this many quiet seconds")->capture_default_str();
  CLI::App* ping = cmd->add_subcommand("ping", "Ping the robot firmware and print its status");
  ping->add_option("--count", args->count, "Number of pings, 1..1000")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  CLI::App* console = cmd->add_subcommand("console", "Interactive raw terminal; piped stdin is sent as is");
  console->add_option("--wait", args->wait_s, "With piped input: quiet seconds after EOF before exiting")
      ->capture_default_str();
  send->callback([args, &exit_code] {
    run_send(*args);
    exit_code = 0;
  });
  ping->callback([args, &exit_code] {
    run_ping(*args);
    exit_code = 0;
  });
  console->callback([args, &exit_code] {
    run_console(*args);
    exit_code = 0;
  });
}

ROBOCOP_COMMAND(add_serial_command);

}  // namespace robocop::cli
