// The firmware on a pseudo-terminal in wall-clock time, see paced_firmware.h.
#include "fil/paced_firmware.h"

#include <algorithm>
#include <thread>

#include "fil/robot_outputs.h"

namespace robocop::fil {

namespace {
const std::string kNoPty;
}

PacedFirmware::PacedFirmware(const std::string& elf_path, double slice_s) : elf_(elf_path), slice_s_(slice_s) {
  boot();
  pty_ = std::make_unique<PtyBridge>();
}

void PacedFirmware::boot() {
  auto avr = std::make_unique<AvrSim>(elf_);
  require_robot_mcu(*avr, elf_);
  watch_robot_pins(*avr, [this] {
    ++pending_shots_;
    ++shots_;
  });
  set_line_sensor_adc(*avr, sensors_);
  avr_ = std::move(avr);
  avr_origin_s_ = now_s_;
}

const std::string& PacedFirmware::pty_path() const { return pty_ ? pty_->slave_path() : kNoPty; }

void PacedFirmware::start() {
  start_ = std::chrono::steady_clock::now() -
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(now_s_));
  started_ = true;
}

void PacedFirmware::run_to(double t_s) {
  if (!started_) start();
  while (now_s_ < t_s) {
    now_s_ = std::min(t_s, now_s_ + slice_s_);
    avr_->run_until_s(now_s_ - avr_origin_s_);
    if (pty_) pty_->pump(*avr_);
    std::this_thread::sleep_until(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(now_s_)));
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  lag_s_ = std::max(0.0, wall_s - now_s_);
}

void PacedFirmware::set_line_sensors(const LineSensorReadings& analog) {
  sensors_ = analog;
  set_line_sensor_adc(*avr_, analog);
}

double PacedFirmware::left_duty() const { return motor_duty(*avr_, true); }
double PacedFirmware::right_duty() const { return motor_duty(*avr_, false); }

int PacedFirmware::take_shots() {
  const int n = pending_shots_;
  pending_shots_ = 0;
  return n;
}

void PacedFirmware::restart_firmware() {
  ++restarts_;
  boot();
}

void PacedFirmware::drop_pty() { pty_.reset(); }

void PacedFirmware::reopen_pty() {
  if (!pty_) pty_ = std::make_unique<PtyBridge>();
}

}  // namespace robocop::fil
