// Timer1 output decoding, see timer1_pwm.h.
#include "fil/timer1_pwm.h"

#include <algorithm>

namespace robocop::fil {
namespace {

// ATmega16/32 data-space addresses (I/O address + 0x20).
constexpr std::uint16_t kTccr1a = 0x4F;
constexpr std::uint16_t kTccr1b = 0x4E;
constexpr std::uint16_t kOcr1aL = 0x4A;
constexpr std::uint16_t kOcr1bL = 0x48;
constexpr std::uint16_t kIcr1L = 0x46;
constexpr std::uint16_t kDdrd = 0x31;
constexpr std::uint16_t kPortd = 0x32;
constexpr int kOc1aBit = 5;  // PD5
constexpr int kOc1bBit = 4;  // PD4

unsigned word(const AvrSim& avr, std::uint16_t low) {
  return static_cast<unsigned>(avr.peek(low)) | (static_cast<unsigned>(avr.peek(static_cast<std::uint16_t>(low + 1))) << 8);
}

}  // namespace

double timer1_output_duty(const AvrSim& avr, Oc1 which) {
  const int bit = which == Oc1::A ? kOc1aBit : kOc1bBit;
  if (!(avr.peek(kDdrd) & (1u << bit))) return 0.0;
  const double port_level = (avr.peek(kPortd) & (1u << bit)) ? 1.0 : 0.0;
  const unsigned a = avr.peek(kTccr1a);
  const unsigned b = avr.peek(kTccr1b);
  const unsigned com = which == Oc1::A ? (a >> 6) & 3u : (a >> 4) & 3u;
  const unsigned cs = b & 7u;
  const unsigned wgm = (((b >> 3) & 3u) << 2) | (a & 3u);
  if (com == 0 || cs == 0) return port_level;
  const unsigned ocr = word(avr, which == Oc1::A ? kOcr1aL : kOcr1bL);
  unsigned top = 0;
  bool fast = true;
  switch (wgm) {
    case 5: top = 0xFF; break;
    case 6: top = 0x1FF; break;
    case 7: top = 0x3FF; break;
    case 14: top = word(avr, kIcr1L); break;
    case 15: top = word(avr, kOcr1aL); break;
    case 1: top = 0xFF; fast = false; break;
    case 2: top = 0x1FF; fast = false; break;
    case 3: top = 0x3FF; fast = false; break;
    case 10: top = word(avr, kIcr1L); fast = false; break;
    case 11: top = word(avr, kOcr1aL); fast = false; break;
    default: return port_level;  // normal / CTC: no PWM on this pin
  }
  if (top == 0) return port_level;
  double high = 0.0;
  if (fast) {
    high = std::min(1.0, static_cast<double>(std::min(ocr, top) + 1u) / static_cast<double>(top + 1u));
  } else {
    high = static_cast<double>(std::min(ocr, top)) / static_cast<double>(top);
  }
  if (com == 3) return 1.0 - high;
  if (com == 2) return high;
  return 0.5;  // toggle on match (modes 14/15 only): 50 % square wave
}

}  // namespace robocop::fil
