# src/robot's tests: kinematics with values derived by hand. Linked with
# robocop_robot alone, which depends on src/common only.
file(GLOB robot_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(robocop_robot_tests ${robot_test_srcs})
target_link_libraries(robocop_robot_tests PRIVATE robocop_robot GTest::gtest_main)
target_compile_options(robocop_robot_tests PRIVATE ${ROBOCOP_WARNINGS})
gtest_discover_tests(robocop_robot_tests DISCOVERY_TIMEOUT 60)
