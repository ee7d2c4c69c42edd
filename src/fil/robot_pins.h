// Where the harness looks for the robot firmware's signals: the same pin
// table as firmware/pins.h and docs/firmware.md (ATmega16/32).
#pragma once

namespace robocop::fil {

struct Pin {
  char port;
  int bit;
};

inline constexpr Pin kLeftEnable{'D', 5};   // OC1A, PWM
inline constexpr Pin kLeftIn1{'B', 0};
inline constexpr Pin kLeftIn2{'B', 1};
inline constexpr Pin kRightEnable{'D', 4};  // OC1B, PWM
inline constexpr Pin kRightIn1{'B', 2};
inline constexpr Pin kRightIn2{'B', 3};
inline constexpr Pin kTrigger{'D', 6};
inline constexpr Pin kFailsafeLed{'D', 7};
inline constexpr int kFirstLineSensorAdc = 0;  // ADC0..ADC4, left to right

// Timer1 PWM period of the firmware: (TOP + 1) * prescaler = 1024 * 8 cycles.
inline constexpr unsigned kPwmPeriodCycles = 8192;

}  // namespace robocop::fil
