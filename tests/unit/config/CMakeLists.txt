# src/config's tests: the robot file (round trip, strictness, the broken
# corpus, docs/robot.md's key tables), the schema machinery. Linked without
# the simulator.
file(GLOB config_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(robocop_config_tests ${config_test_srcs})
target_link_libraries(robocop_config_tests PRIVATE robocop_config GTest::gtest_main)
target_compile_options(robocop_config_tests PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_config_tests PRIVATE
  ROBOCOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(robocop_config_tests DISCOVERY_TIMEOUT 60)
