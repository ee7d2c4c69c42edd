// The firmware's protocol handler (firmware/fw_link.c, compiled for the
// host) behind the fw_hw_* hooks, recording what it executed; plus a lossy
// byte channel that corrupts or drops bytes with a seeded generator.
// One FakeFirmware is active at a time (the hooks are global functions).
#pragma once

#include <cstdint>
#include <mutex>
#include <random>
#include <utility>
#include <vector>

#include "fw_link.h"

namespace robocop::test {

struct Executed {
  std::vector<std::pair<int, int>> wheels;  // commanded, per mille, in execution order
  int fires = 0;
  int failsafe_stops = 0;  // stops by the firmware's own failsafe (not commands)
};

class FakeFirmware {
public:
  FakeFirmware();
  ~FakeFirmware();
  void rx(std::uint8_t byte, std::uint16_t now_ms) { fw_link_rx(&link_, byte, now_ms); }
  void poll(std::uint16_t now_ms) {
    in_poll_ = true;  // a wheel change from fw_link_poll is the failsafe
    fw_link_poll(&link_, now_ms);
    in_poll_ = false;
  }
  // Bytes the firmware sent since the last call.
  std::vector<std::uint8_t> take_tx();
  Executed executed() const;
  std::pair<int, int> wheels() const;
  std::uint16_t sensors[RP_SENSOR_COUNT] = {11, 222, 333, 444, 1023};
  fw_link_t link_;

  // hook targets
  void on_wheels(int l, int r);
  void on_fire();
  void on_send(const std::uint8_t* p, std::uint8_t n);

private:
  bool in_poll_ = false;
  mutable std::mutex mu_;
  Executed done_;
  std::pair<int, int> wheels_{0, 0};
  std::vector<std::uint8_t> tx_;
};

// Each byte is dropped with probability p_drop, else replaced by a different
// random byte with probability p_corrupt.
class LossyChannel {
public:
  LossyChannel(std::uint32_t seed, double p_drop, double p_corrupt)
      : rng_(seed), p_drop_(p_drop), p_corrupt_(p_corrupt) {}
  std::vector<std::uint8_t> pass(const std::vector<std::uint8_t>& in);
  void set_rates(double p_drop, double p_corrupt) {
    p_drop_ = p_drop;
    p_corrupt_ = p_corrupt;
  }
  long dropped = 0;
  long corrupted = 0;
  long total = 0;

private:
  std::mt19937 rng_;
  double p_drop_;
  double p_corrupt_;
};

}  // namespace robocop::test
