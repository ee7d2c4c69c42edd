// One AVR running a firmware ELF under libsimavr, in simulated time only.
//
// Time is the AVR's cycle counter: run_until(c) executes instructions (and
// sleeps, which simavr fast-forwards to the next timer event) until the
// cycle count reaches c, overshooting by at most one instruction. Nothing
// here reads the wall clock, so the same ELF with the same inputs at the same
// cycles gives the same run, bit for bit.
// The USART is bridged to byte queues: uart_send() queues bytes for the
// firmware and feeds them whenever simavr's receive FIFO signals room (XON);
// bytes queued before the firmware first enabled its receiver wait instead
// of being lost. Bytes the firmware transmits are collected for
// uart_take_output(). Output pins are observed through on_pin() callbacks
// stamped with the cycle of each change; ADC inputs are set in millivolts.
// The ELF must carry simavr's .mmcu section (MCU name and F_CPU); AVCC and
// AREF default to 5 V. A bad or missing ELF throws InputError; a firmware
// crash throws std::runtime_error.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

struct avr_t;
struct avr_irq_t;

namespace robocop::fil {

class AvrSim {
public:
  using PinCallback = std::function<void(std::uint64_t cycle, bool level)>;

  explicit AvrSim(const std::string& elf_path);
  ~AvrSim();
  AvrSim(const AvrSim&) = delete;
  AvrSim& operator=(const AvrSim&) = delete;

  const std::string& mcu() const { return mcu_; }
  std::uint32_t frequency_hz() const { return frequency_; }
  std::uint64_t cycle() const;
  double now_s() const { return static_cast<double>(cycle()) / frequency_; }
  std::uint64_t cycles_at(double t_s) const;

  void run_until(std::uint64_t cycle);
  void run_until_s(double t_s) { run_until(cycles_at(t_s)); }

  // USART 0.
  void uart_send(std::span<const std::uint8_t> bytes);
  std::size_t uart_queued() const { return to_avr_.size(); }
  bool uart_receiver_enabled() const { return rx_enabled_; }
  // Cycle at which the most recent byte was handed to simavr's receiver.
  std::uint64_t uart_last_input_cycle() const { return last_input_cycle_; }
  std::vector<std::uint8_t> uart_take_output();
  std::size_t uart_output_available() const { return from_avr_.size(); }

  // Output pin observation; port is 'A'..'D'. The level starts low.
  void on_pin(char port, int pin, PinCallback cb);
  bool pin_level(char port, int pin) const;

  // Analog input on ADC channel `channel`, in millivolts.
  void set_adc_mv(int channel, std::uint32_t millivolts);
  std::uint32_t avcc_mv() const;

  // Raw data-space byte (registers, I/O, SRAM) without side effects, for tests.
  std::uint8_t peek(std::uint16_t data_address) const;

private:
  struct PinWatch {
    AvrSim* self;
    int index;  // port * 8 + pin
  };
  static void on_uart_output(avr_irq_t* irq, std::uint32_t value, void* param);
  static void on_uart_xon(avr_irq_t* irq, std::uint32_t value, void* param);
  static void on_uart_xoff(avr_irq_t* irq, std::uint32_t value, void* param);
  static void on_pin_change(avr_irq_t* irq, std::uint32_t value, void* param);
  void pump_uart();
  void watch_port(char port);

  avr_t* avr_ = nullptr;
  std::string mcu_;
  std::uint32_t frequency_ = 0;
  std::deque<std::uint8_t> to_avr_;
  std::deque<std::uint8_t> from_avr_;
  bool rx_enabled_ = false;
  bool xon_ = false;
  bool pumping_ = false;
  std::uint64_t last_input_cycle_ = 0;
  avr_irq_t* uart_input_ = nullptr;
  std::vector<std::unique_ptr<PinWatch>> watches_;
  std::vector<bool> watched_ports_ = std::vector<bool>(4, false);
  std::vector<bool> level_ = std::vector<bool>(32, false);
  std::vector<std::vector<PinCallback>> callbacks_ = std::vector<std::vector<PinCallback>>(32);
};

}  // namespace robocop::fil
