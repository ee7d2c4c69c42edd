// The robot firmware's pins as the motors, the gun and the LDRs see them:
// the signed duty of each motor, the trigger's rising edges, and the five
// line-sensor voltages on the ADC. Shared by the in-process firmware
// actuation (firmware_actuation.h) and the firmware on a pseudo-terminal
// (paced_firmware.h), so both read the firmware the same way.
//
// motor_duty(): the PWM duty on the motor's enable pin (OC1A left, OC1B
// right, decoded from Timer1, timer1_pwm.h) signed by its two direction
// pins: IN1 high drives forward, IN2 high reverse, both equal (coast or
// brake) drive nothing. set_line_sensor_adc(): reading r (0..1023) becomes
// ceil(r * AVCC / 1023) mV on ADC0..ADC4, which the AVR's 10-bit conversion
// turns back into exactly r. watch_robot_pins() registers the direction
// pins (so their levels are tracked) and calls on_fire at each rising edge
// of the trigger pin. require_robot_mcu() throws InputError unless the ELF
// was built for an MCU with this pin table (atmega16 or atmega32).
#pragma once

#include <functional>
#include <string>

#include "common/line_sensors.h"
#include "fil/avr_sim.h"

namespace robocop::fil {

double motor_duty(const AvrSim& avr, bool left);
void set_line_sensor_adc(AvrSim& avr, const LineSensorReadings& analog);
void watch_robot_pins(AvrSim& avr, std::function<void()> on_fire);
void require_robot_mcu(const AvrSim& avr, const std::string& elf_path);

}  // namespace robocop::fil
