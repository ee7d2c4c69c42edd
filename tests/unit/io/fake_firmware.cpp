// Host-side fake robot around the real firmware protocol handler.
#include "fake_firmware.h"

#include <stdexcept>

namespace robocop::test {
namespace {
FakeFirmware* active = nullptr;
}

FakeFirmware::FakeFirmware() {
  if (active) throw std::logic_error("one FakeFirmware at a time");
  active = this;
  fw_link_init(&link_, 0);
}

FakeFirmware::~FakeFirmware() { active = nullptr; }

std::vector<std::uint8_t> FakeFirmware::take_tx() {
  std::lock_guard<std::mutex> g(mu_);
  std::vector<std::uint8_t> out;
  out.swap(tx_);
  return out;
}

Executed FakeFirmware::executed() const {
  std::lock_guard<std::mutex> g(mu_);
  return done_;
}

std::pair<int, int> FakeFirmware::wheels() const {
  std::lock_guard<std::mutex> g(mu_);
  return wheels_;
}

void FakeFirmware::on_wheels(int l, int r) {
  std::lock_guard<std::mutex> g(mu_);
  wheels_ = {l, r};
  if (in_poll_) {
    ++done_.failsafe_stops;
  } else {
    done_.wheels.emplace_back(l, r);
  }
}

void FakeFirmware::on_fire() {
  std::lock_guard<std::mutex> g(mu_);
  ++done_.fires;
}

void FakeFirmware::on_send(const std::uint8_t* p, std::uint8_t n) {
  std::lock_guard<std::mutex> g(mu_);
  tx_.insert(tx_.end(), p, p + n);
}

std::vector<std::uint8_t> LossyChannel::pass(const std::vector<std::uint8_t>& in) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint8_t> out;
  out.reserve(in.size());
  for (std::uint8_t b : in) {
    ++total;
    const double x = u(rng_);
    if (x < p_drop_) {
      ++dropped;
      continue;
    }
    if (x < p_drop_ + p_corrupt_) {
      ++corrupted;
      b = static_cast<std::uint8_t>(b ^ static_cast<std::uint8_t>(1 + rng_() % 255));
    }
    out.push_back(b);
  }
  return out;
}

}  // namespace robocop::test

extern "C" {
void fw_hw_set_wheels(int16_t l, int16_t r) { robocop::test::active->on_wheels(l, r); }
void fw_hw_fire(void) { robocop::test::active->on_fire(); }
void fw_hw_read_sensors(uint16_t out[RP_SENSOR_COUNT]) {
  for (unsigned i = 0; i < RP_SENSOR_COUNT; ++i) out[i] = robocop::test::active->sensors[i];
}
uint16_t fw_hw_rx_overruns(void) { return 0; }
void fw_hw_send(const uint8_t* p, uint8_t n) { robocop::test::active->on_send(p, n); }
}
