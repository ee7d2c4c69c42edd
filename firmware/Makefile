# Builds the robot firmware and the tutorial sample for one AVR, checks the
# size budget (flash <= 8 KB, static RAM <= 512 B) and flashes with avrdude.
#   make MCU=atmega16 OUT=build            build + avr-size
#   make flash MCU=atmega32 PORT=/dev/ttyUSB0 PROGRAMMER=usbasp
#   make flash-sample ...                  the tutorial's USART sample instead
# CMake calls this Makefile (firmware/CMakeLists.txt) with OUT set to its
# build directory.
MCU ?= atmega16
F_CPU ?= 16000000UL
OUT ?= build
PORT ?= /dev/ttyUSB0
PROGRAMMER ?= usbasp
AVRDUDE_PART = $(if $(filter atmega16,$(MCU)),m16,$(if $(filter atmega32,$(MCU)),m32,$(MCU)))
FLASH_BUDGET ?= 8192
RAM_BUDGET ?= 512

ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
FW := $(ROOT)/firmware
CC = avr-gcc
OBJCOPY = avr-objcopy
SIZE = avr-size
CFLAGS = -mmcu=$(MCU) -DF_CPU=$(F_CPU) -Os -std=gnu99 -Wall -Wextra -Wpedantic -Wshadow \
  -Wconversion -Werror -ffunction-sections -fdata-sections \
  -DROBOCOP_SIMAVR_SECTION -DROBOCOP_MCU_NAME=\"$(MCU)\" -I/usr/include/simavr \
  -I$(ROOT) -I$(ROOT)/protocol -I$(FW)
LDFLAGS = -Wl,--gc-sections -Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

FW_SRCS = $(FW)/main.c $(FW)/usart.c $(FW)/clock.c $(FW)/motors.c $(FW)/shooter.c \
  $(FW)/ldr.c $(FW)/fw_link.c $(ROOT)/protocol/rp_crc16.c $(ROOT)/protocol/rp_frame.c \
  $(ROOT)/protocol/rp_msg.c
SAMPLE_SRCS = $(FW)/examples/usart_sample.c $(FW)/usart.c
HDRS = $(wildcard $(FW)/*.h) $(wildcard $(ROOT)/protocol/*.h)

FW_ELF = $(OUT)/robocop_fw_$(MCU).elf
SAMPLE_ELF = $(OUT)/examples/usart_sample_$(MCU).elf

# Flash = .text + .data, static RAM = .data + .bss (stack not included);
# the .mmcu section is simavr metadata and is neither flashed nor counted.
define check_size
	@$(SIZE) -C --mcu=$(MCU) $(1) | grep -E "Program|Data" || true
	@$(SIZE) -A $(1) | awk '$$1==".text"{t=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} END { \
	  f=t+d; r=d+b; \
	  printf "%s: flash %d / $(FLASH_BUDGET) B, static RAM %d / $(RAM_BUDGET) B\n", "$(notdir $(1))", f, r; \
	  if (f > $(FLASH_BUDGET) || r > $(RAM_BUDGET)) { print "size budget exceeded"; exit 1 } }'
endef

.PHONY: all flash flash-sample clean
all: $(FW_ELF) $(FW_ELF:.elf=.hex) $(SAMPLE_ELF) $(SAMPLE_ELF:.elf=.hex)

$(FW_ELF): $(FW_SRCS) $(HDRS) $(FW)/Makefile
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(FW_SRCS)
	$(call check_size,$@)

$(SAMPLE_ELF): $(SAMPLE_SRCS) $(HDRS) $(FW)/Makefile
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $(SAMPLE_SRCS)
	$(call check_size,$@)

# The .mmcu section (simavr metadata) is not flashed.
%.hex: %.elf
	$(OBJCOPY) -O ihex -R .eeprom -R .mmcu $< $@

flash: $(FW_ELF:.elf=.hex)
	avrdude -c $(PROGRAMMER) -p $(AVRDUDE_PART) -P $(PORT) -U flash:w:$<:i

flash-sample: $(SAMPLE_ELF:.elf=.hex)
	avrdude -c $(PROGRAMMER) -p $(AVRDUDE_PART) -P $(PORT) -U flash:w:$<:i

clean:
	rm -f $(OUT)/robocop_fw_*.elf $(OUT)/robocop_fw_*.hex $(OUT)/examples/usart_sample_*.*
