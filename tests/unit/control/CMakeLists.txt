# src/control's tests, in two executables:
#  - robocop_control_tests: the brain alone, linked without the simulator
#    (the state machine from scripted observations, followers, interlock,
#    tracker, PID); tests/CMakeLists.txt checks that robocop_sim stays out;
#  - robocop_control_sim_tests: the brain driving the simulator (closed loops,
#    whole missions, rendered frames).
set(control_sim_test_srcs
  ${CMAKE_CURRENT_SOURCE_DIR}/test_line_closed_loop.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_line_fit.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_mission.cpp)
file(GLOB control_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM control_test_srcs ${control_sim_test_srcs})

add_executable(robocop_control_tests ${control_test_srcs})
target_link_libraries(robocop_control_tests PRIVATE robocop_control GTest::gtest_main)
target_compile_options(robocop_control_tests PRIVATE ${ROBOCOP_WARNINGS})
gtest_discover_tests(robocop_control_tests DISCOVERY_TIMEOUT 120)

add_executable(robocop_control_sim_tests ${control_sim_test_srcs})
target_link_libraries(robocop_control_sim_tests PRIVATE robocop_control robocop_sim GTest::gtest_main)
target_compile_options(robocop_control_sim_tests PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_control_sim_tests PRIVATE ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(robocop_control_sim_tests DISCOVERY_TIMEOUT 120)
