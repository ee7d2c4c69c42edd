// What Timer1 of an ATmega16/32 drives onto OC1A/OC1B, decoded from its
// registers the way the chip executes them.
//
// simavr 1.6 schedules the compare-match pin edges of a fast-PWM timer
// wrongly whenever other cycle timers are active (measured here: with the
// ADC scan running, a 50 % OCR1A setting produced 14.9 % high time on the
// pin), so the harness does not time pin edges; it reads TCCR1A/B, OCR1x,
// ICR1, DDRD and PORTD from the simulated data space and applies the
// datasheet: fast PWM (modes 5, 6, 7, 14, 15) non-inverting duty is
// (OCR + 1) / (TOP + 1), inverting is the complement, phase-correct modes
// (1, 2, 3, 10, 11) give OCR / TOP; a disconnected output (COM1x = 0) or a
// stopped clock shows the PORTD bit; a pin whose DDRD bit is clear drives
// nothing (0). Data-space addresses are those of the ATmega16 and ATmega32,
// which share this layout.
#pragma once

#include "fil/avr_sim.h"

namespace robocop::fil {

enum class Oc1 { A, B };

// Fraction of time [0, 1] the pin is driven high.
double timer1_output_duty(const AvrSim& avr, Oc1 which);

}  // namespace robocop::fil
