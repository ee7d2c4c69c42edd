# Firmware-in-the-loop tests: the real firmware ELFs under libsimavr.
if(NOT TARGET robocop_fil OR NOT ROBOCOP_FIRMWARE)
  return()
endif()
set(fw_dir ${CMAKE_BINARY_DIR}/firmware)
file(GLOB fil_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_fil ${fil_tests})
target_link_libraries(test_fil PRIVATE robocop_fil GTest::gtest_main)
target_compile_options(test_fil PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(test_fil PRIVATE
  ROBOCOP_FW_ELF_ATMEGA16="${fw_dir}/robocop_fw_atmega16.elf"
  ROBOCOP_FW_ELF_ATMEGA32="${fw_dir}/robocop_fw_atmega32.elf"
  ROBOCOP_FW_SAMPLE_ELF="${fw_dir}/examples/usart_sample_atmega16.elf")
add_dependencies(test_fil firmware)
set(fil_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
gtest_discover_tests(test_fil PROPERTIES LABELS fil ENVIRONMENT "${fil_env}")
if(TARGET robocop)
  add_test(NAME fil_cli_fw_sim_serial
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_fw_sim.sh $<TARGET_FILE:robocop>
                   ${fw_dir}/examples/usart_sample_atmega16.elf ${fw_dir}/robocop_fw_atmega16.elf)
  set_tests_properties(fil_cli_fw_sim_serial PROPERTIES LABELS fil TIMEOUT 60 ENVIRONMENT "${fil_env}")
endif()
