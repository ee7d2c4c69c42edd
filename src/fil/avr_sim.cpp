// libsimavr wrapper, see avr_sim.h.
#include "fil/avr_sim.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <avr_adc.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>
#include <sim_irq.h>

#include "common/errors.h"

namespace robocop::fil {
namespace {

constexpr std::uint16_t kEmAvr = 83;  // ELF e_machine for Atmel AVR

void check_elf_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("firmware ELF '" + path + "': cannot open file");
  unsigned char h[20] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (in.gcount() < static_cast<std::streamsize>(sizeof h) || std::memcmp(h, "\x7f" "ELF", 4) != 0) {
    throw InputError("firmware ELF '" + path + "': not an ELF file");
  }
  const std::string what = "firmware ELF '" + path + "': ";
  if (h[4] != 1)
    throw InputError(what + "class byte " + std::to_string(h[4]) + ", expected 1 (a 32-bit ELF, as avr-gcc writes)");
  if (h[5] != 1)
    throw InputError(what + "data byte " + std::to_string(h[5]) + ", expected 1 (little-endian, as avr-gcc writes)");
  const std::uint16_t machine = static_cast<std::uint16_t>(h[18] | (h[19] << 8));
  if (machine != kEmAvr)
    throw InputError(what + "e_machine " + std::to_string(machine) + ", expected 83 (Atmel AVR): built for another CPU?");
}

void free_firmware(elf_firmware_t& f) {
  std::free(f.flash);
  std::free(f.eeprom);
  std::free(f.fuse);
  std::free(f.lockbits);
#if ELF_SYMBOLS
  for (std::uint32_t i = 0; i < f.symbolcount; ++i) std::free(f.symbol[i]);
  std::free(f.symbol);
#endif
}

// Keeps the host fast: no pacing to real time while the AVR sleeps.
void no_sleep(avr_t*, avr_cycle_count_t) {}

// Registered at the target cycle so that a sleeping AVR wakes exactly there.
avr_cycle_count_t stop_here(avr_t*, avr_cycle_count_t, void*) { return 0; }

void quiet_logger(avr_t*, const int level, const char* format, va_list ap) {
  if (level <= LOG_ERROR) std::vfprintf(stderr, format, ap);
}

}  // namespace

AvrSim::AvrSim(const std::string& elf_path) {
  check_elf_header(elf_path);
  avr_global_logger_set(&quiet_logger);
  auto fw = std::make_unique<elf_firmware_t>();
  std::memset(fw.get(), 0, sizeof(elf_firmware_t));
  if (elf_read_firmware(elf_path.c_str(), fw.get()) != 0 || fw->flashsize == 0) {
    free_firmware(*fw);
    throw InputError("firmware ELF '" + elf_path + "': no loadable .text");
  }
  if (fw->mmcu[0] == '\0' || fw->frequency == 0) {
    free_firmware(*fw);
    throw InputError("firmware ELF '" + elf_path +
                     "': no simavr .mmcu section (MCU name and F_CPU); build it with "
                     "AVR_MCU(F_CPU, \"atmega16\") as firmware/main.c does");
  }
  mcu_ = fw->mmcu;
  avr_ = avr_make_mcu_by_name(fw->mmcu);
  if (!avr_) {
    free_firmware(*fw);
    throw InputError("firmware ELF '" + elf_path + "': MCU '" + mcu_ + "' unknown to simavr");
  }
  avr_init(avr_);
  avr_load_firmware(avr_, fw.get());
  free_firmware(*fw);
  avr_->frequency = fw->frequency;
  if (!avr_->vcc) avr_->vcc = 5000;
  if (!avr_->avcc) avr_->avcc = 5000;
  if (!avr_->aref) avr_->aref = 5000;
  avr_->sleep = &no_sleep;
  avr_->log = LOG_ERROR;
  frequency_ = avr_->frequency;

  std::uint32_t flags = 0;
  avr_ioctl(avr_, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
  flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);
  avr_ioctl(avr_, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
  uart_input_ = avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_INPUT);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                          &AvrSim::on_uart_output, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XON),
                          &AvrSim::on_uart_xon, this);
  avr_irq_register_notify(avr_io_getirq(avr_, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUT_XOFF),
                          &AvrSim::on_uart_xoff, this);
}

AvrSim::~AvrSim() {
  if (avr_) {
    avr_terminate(avr_);
    std::free(avr_);
  }
}

std::uint64_t AvrSim::cycle() const { return avr_->cycle; }

std::uint64_t AvrSim::cycles_at(double t_s) const {
  if (!(t_s >= 0.0)) return 0;
  return static_cast<std::uint64_t>(t_s * frequency_ + 0.5);
}

void AvrSim::run_until(std::uint64_t target) {
  if (avr_->cycle >= target) return;
  avr_cycle_timer_register(avr_, target - avr_->cycle, &stop_here, this);
  while (avr_->cycle < target) {
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
      avr_cycle_timer_cancel(avr_, &stop_here, this);
      throw std::runtime_error("simavr: firmware " + std::string(state == cpu_Done ? "stopped" : "crashed") +
                               " at cycle " + std::to_string(avr_->cycle));
    }
  }
  avr_cycle_timer_cancel(avr_, &stop_here, this);
}

void AvrSim::uart_send(std::span<const std::uint8_t> bytes) {
  to_avr_.insert(to_avr_.end(), bytes.begin(), bytes.end());
  pump_uart();
}

std::vector<std::uint8_t> AvrSim::uart_take_output() {
  std::vector<std::uint8_t> out(from_avr_.begin(), from_avr_.end());
  from_avr_.clear();
  return out;
}

void AvrSim::pump_uart() {
  if (pumping_) return;  // raising INPUT can call back into XON/XOFF
  pumping_ = true;
  while (xon_ && !to_avr_.empty()) {
    const std::uint8_t b = to_avr_.front();
    to_avr_.pop_front();
    last_input_cycle_ = avr_->cycle;
    avr_raise_irq(uart_input_, b);
  }
  pumping_ = false;
}

void AvrSim::on_uart_output(avr_irq_t*, std::uint32_t value, void* param) {
  static_cast<AvrSim*>(param)->from_avr_.push_back(static_cast<std::uint8_t>(value));
}

void AvrSim::on_uart_xon(avr_irq_t*, std::uint32_t, void* param) {
  auto* self = static_cast<AvrSim*>(param);
  self->rx_enabled_ = true;
  self->xon_ = true;
  self->pump_uart();
}

void AvrSim::on_uart_xoff(avr_irq_t*, std::uint32_t, void* param) {
  static_cast<AvrSim*>(param)->xon_ = false;
}

void AvrSim::watch_port(char port) {
  const int p = port - 'A';
  if (watched_ports_[static_cast<std::size_t>(p)]) return;
  watched_ports_[static_cast<std::size_t>(p)] = true;
  for (int pin = 0; pin < 8; ++pin) {
    avr_irq_t* irq = avr_io_getirq(avr_, AVR_IOCTL_IOPORT_GETIRQ(port), pin);
    if (!irq) throw std::runtime_error(std::string("simavr: no port ") + port + " on " + mcu_);
    watches_.push_back(std::make_unique<PinWatch>(PinWatch{this, p * 8 + pin}));
    avr_irq_register_notify(irq, &AvrSim::on_pin_change, watches_.back().get());
  }
}

void AvrSim::on_pin(char port, int pin, PinCallback cb) {
  if (port < 'A' || port > 'D' || pin < 0 || pin > 7) throw std::invalid_argument("AvrSim::on_pin");
  watch_port(port);
  callbacks_[static_cast<std::size_t>((port - 'A') * 8 + pin)].push_back(std::move(cb));
}

bool AvrSim::pin_level(char port, int pin) const {
  return level_[static_cast<std::size_t>((port - 'A') * 8 + pin)];
}

void AvrSim::on_pin_change(avr_irq_t*, std::uint32_t value, void* param) {
  auto* w = static_cast<PinWatch*>(param);
  const auto i = static_cast<std::size_t>(w->index);
  const bool level = (value & 1u) != 0;
  if (w->self->level_[i] == level) return;
  w->self->level_[i] = level;
  for (auto& cb : w->self->callbacks_[i]) cb(w->self->avr_->cycle, level);
}

void AvrSim::set_adc_mv(int channel, std::uint32_t millivolts) {
  avr_raise_irq(avr_io_getirq(avr_, AVR_IOCTL_ADC_GETIRQ, static_cast<std::uint32_t>(ADC_IRQ_ADC0 + channel)),
                millivolts);
}

std::uint32_t AvrSim::avcc_mv() const { return avr_->avcc; }

std::uint8_t AvrSim::peek(std::uint16_t data_address) const {
  if (data_address > avr_->ramend) throw std::out_of_range("AvrSim::peek");
  return avr_->data[data_address];
}

}  // namespace robocop::fil
