# The real robot's path without hardware: the run loop, its faults and the
# `robocop run` command against the real firmware ELF under simavr on real
# pseudo-terminals, with cv::VideoCapture on real files and streams. Links
# the run library and the firmware alone, never the simulator (checked in
# tests/CMakeLists.txt), except the one closed-loop test, which runs the
# simulated world in another process (`robocop fw-sim --world`).
if(NOT TARGET robocop_avr OR NOT ROBOCOP_FIRMWARE)
  return()
endif()
set(fw_elf ${CMAKE_BINARY_DIR}/firmware/robocop_fw_atmega16.elf)
file(GLOB run_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(robocop_run_tests ${run_tests})
target_link_libraries(robocop_run_tests PRIVATE robocop_run robocop_avr nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_options(robocop_run_tests PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_run_tests PRIVATE ROBOCOP_FW_ELF="${fw_elf}" ROBOCOP_EXE="$<TARGET_FILE:robocop>"
                                                     ROBOCOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(robocop_run_tests firmware robocop)
set(run_env "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/unit/fil/lsan.supp")
# Wall-clock tests with 0.3 s bounds: RUN_SERIAL, so that other tests do not
# starve the firmware's thread or the run's (about 45 s in all).
gtest_discover_tests(robocop_run_tests PROPERTIES LABELS run RUN_SERIAL TRUE ENVIRONMENT "${run_env}"
                     DISCOVERY_TIMEOUT 30)

# The one closed-loop test: fw-sim --world default and run, in wall-clock time
# (2-3 minutes). It only starts processes, so it links nothing of the project.
add_executable(robocop_closed_loop_test ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop_test.cpp)
target_link_libraries(robocop_closed_loop_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_options(robocop_closed_loop_test PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_closed_loop_test PRIVATE ROBOCOP_FW_ELF="${fw_elf}" ROBOCOP_EXE="$<TARGET_FILE:robocop>")
add_dependencies(robocop_closed_loop_test firmware robocop)
# RUN_SERIAL: real time on a machine shared with other tests is not real time.
gtest_discover_tests(robocop_closed_loop_test PROPERTIES LABELS "slow;run" TIMEOUT 1200 RUN_SERIAL TRUE
                     ENVIRONMENT "${run_env}")
