# The AVR firmware, built by firmware/Makefile with avr-gcc for each MCU:
#   ${CMAKE_CURRENT_BINARY_DIR}/robocop_fw_<mcu>.elf / .hex
#   ${CMAKE_CURRENT_BINARY_DIR}/examples/usart_sample_<mcu>.elf / .hex
# The Makefile prints avr-size and fails when flash > 8 KB or static RAM > 512 B.
# Tests get the ELF paths from the ROBOCOP_FW_ELF_* variables set here.
find_program(AVR_GCC avr-gcc)
find_program(MAKE_PROGRAM NAMES gmake make)
if(NOT AVR_GCC)
  message(WARNING "avr-gcc not found: firmware and firmware tests are skipped")
  return()
endif()

file(GLOB fw_deps CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.c ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/examples/*.c ${CMAKE_CURRENT_SOURCE_DIR}/Makefile
  ${PROJECT_SOURCE_DIR}/protocol/*.c ${PROJECT_SOURCE_DIR}/protocol/*.h)

set(fw_outputs)
foreach(mcu atmega16 atmega32)
  set(elf ${CMAKE_CURRENT_BINARY_DIR}/robocop_fw_${mcu}.elf)
  set(sample ${CMAKE_CURRENT_BINARY_DIR}/examples/usart_sample_${mcu}.elf)
  add_custom_command(
    OUTPUT ${elf} ${sample}
    COMMAND ${MAKE_PROGRAM} --no-print-directory -f ${CMAKE_CURRENT_SOURCE_DIR}/Makefile
            MCU=${mcu} OUT=${CMAKE_CURRENT_BINARY_DIR} all
    DEPENDS ${fw_deps}
    COMMENT "avr-gcc: firmware for ${mcu}"
    VERBATIM)
  list(APPEND fw_outputs ${elf} ${sample})
endforeach()
add_custom_target(firmware ALL DEPENDS ${fw_outputs})

set(ROBOCOP_FW_ELF_ATMEGA16 ${CMAKE_CURRENT_BINARY_DIR}/robocop_fw_atmega16.elf CACHE INTERNAL "")
set(ROBOCOP_FW_ELF_ATMEGA32 ${CMAKE_CURRENT_BINARY_DIR}/robocop_fw_atmega32.elf CACHE INTERNAL "")
set(ROBOCOP_FW_SAMPLE_ELF ${CMAKE_CURRENT_BINARY_DIR}/examples/usart_sample_atmega16.elf CACHE INTERNAL "")
