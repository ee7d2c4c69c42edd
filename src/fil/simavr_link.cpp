// ByteLink over the simavr USART bridge, see simavr_link.h.
#include "fil/simavr_link.h"

#include <algorithm>

namespace robocop::fil {

std::size_t SimavrLink::read(std::span<std::uint8_t> buf, double timeout_s) {
  const std::uint64_t end = avr_.cycle() + avr_.cycles_at(std::max(0.0, timeout_s));
  const std::uint64_t step = std::max<std::uint64_t>(1, avr_.cycles_at(step_s_));
  while (pending_.empty()) {
    auto got = avr_.uart_take_output();
    pending_.insert(pending_.end(), got.begin(), got.end());
    if (!pending_.empty() || avr_.cycle() >= end) break;
    avr_.run_until(std::min(end, avr_.cycle() + step));
  }
  const std::size_t n = std::min(buf.size(), pending_.size());
  std::copy_n(pending_.begin(), n, buf.begin());
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
  return n;
}

}  // namespace robocop::fil
