// Firmware-in-the-loop actuation, see firmware_actuation.h.
#include "fil/firmware_actuation.h"

#include <algorithm>
#include <filesystem>

#include "fil/robot_pins.h"
#include "fil/timer1_pwm.h"
#include "common/errors.h"

namespace robocop::fil {

FirmwareActuation::FirmwareActuation(const std::string& elf_path, io::LinkConfig link)
    : name_("firmware:" + std::filesystem::path(elf_path).filename().string()),
      avr_(elf_path),
      link_(avr_),
      robot_(link_, link) {
  if (avr_.mcu() != "atmega16" && avr_.mcu() != "atmega32") {
    throw InputError("firmware ELF '" + elf_path + "': built for " + avr_.mcu() +
                     ", expected atmega16 or atmega32 (the robot's pin table)");
  }
  for (Pin p : {kLeftIn1, kLeftIn2, kRightIn1, kRightIn2}) avr_.on_pin(p.port, p.bit, [](std::uint64_t, bool) {});
  avr_.on_pin(kTrigger.port, kTrigger.bit, [this](std::uint64_t, bool v) {
    if (v) {
      ++pending_fire_;
      ++shots_;
    }
  });
}

void FirmwareActuation::command(const robot::Command& cmd, double t_s) {
  avr_.run_until_s(t_s);
  if (severed_) return;
  robot_.set_wheels(std::clamp(cmd.left, -1.0, 1.0), std::clamp(cmd.right, -1.0, 1.0));
  if (cmd.fire) robot_.fire();
}

double FirmwareActuation::signed_duty(bool left) const {
  const Pin in1 = left ? kLeftIn1 : kRightIn1;
  const Pin in2 = left ? kLeftIn2 : kRightIn2;
  const bool a = avr_.pin_level(in1.port, in1.bit);
  const bool b = avr_.pin_level(in2.port, in2.bit);
  if (a == b) return 0.0;  // both low (coast) or both high (brake): no drive
  const double d = timer1_output_duty(avr_, left ? Oc1::A : Oc1::B);
  return a ? d : -d;
}

sim::ActuatorOutputs FirmwareActuation::advance(double t_s, const LineSensorReadings& analog) {
  const std::uint32_t avcc = avr_.avcc_mv();
  for (int i = 0; i < kLineSensorCount; ++i) {
    const std::uint32_t r = std::min<std::uint32_t>(analog[static_cast<std::size_t>(i)], kLineSensorMax);
    avr_.set_adc_mv(kFirstLineSensorAdc + i, (r * avcc + kLineSensorMax - 1) / kLineSensorMax);
  }
  avr_.run_until_s(t_s);
  out_.left = signed_duty(true);
  out_.right = signed_duty(false);
  out_.fire = pending_fire_ > 0;
  pending_fire_ = 0;
  if (!severed_) {
    sensors_ = robot_.read_line_sensors();
    robot_.keepalive();
  }
  return out_;
}

std::unique_ptr<sim::Actuation> make_firmware_actuation(const std::string& elf_path) {
  return std::make_unique<FirmwareActuation>(elf_path);
}

}  // namespace robocop::fil
