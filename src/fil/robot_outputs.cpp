// The robot firmware's pins, see robot_outputs.h.
#include "fil/robot_outputs.h"

#include <algorithm>

#include "common/errors.h"
#include "fil/robot_pins.h"
#include "fil/timer1_pwm.h"

namespace robocop::fil {

double motor_duty(const AvrSim& avr, bool left) {
  const Pin in1 = left ? kLeftIn1 : kRightIn1;
  const Pin in2 = left ? kLeftIn2 : kRightIn2;
  const bool a = avr.pin_level(in1.port, in1.bit);
  const bool b = avr.pin_level(in2.port, in2.bit);
  if (a == b) return 0.0;  // both low (coast) or both high (brake): no drive
  const double d = timer1_output_duty(avr, left ? Oc1::A : Oc1::B);
  return a ? d : -d;
}

void set_line_sensor_adc(AvrSim& avr, const LineSensorReadings& analog) {
  const std::uint32_t avcc = avr.avcc_mv();
  for (int i = 0; i < kLineSensorCount; ++i) {
    const std::uint32_t r = std::min<std::uint32_t>(analog[static_cast<std::size_t>(i)], kLineSensorMax);
    avr.set_adc_mv(kFirstLineSensorAdc + i, (r * avcc + kLineSensorMax - 1) / kLineSensorMax);
  }
}

void watch_robot_pins(AvrSim& avr, std::function<void()> on_fire) {
  for (Pin p : {kLeftIn1, kLeftIn2, kRightIn1, kRightIn2}) avr.on_pin(p.port, p.bit, [](std::uint64_t, bool) {});
  avr.on_pin(kTrigger.port, kTrigger.bit, [fire = std::move(on_fire)](std::uint64_t, bool v) {
    if (v) fire();
  });
}

void require_robot_mcu(const AvrSim& avr, const std::string& elf_path) {
  if (avr.mcu() != "atmega16" && avr.mcu() != "atmega32") {
    throw InputError("firmware ELF '" + elf_path + "': built for " + avr.mcu() +
                     ", expected atmega16 or atmega32 (the robot's pin table)");
  }
}

}  // namespace robocop::fil
