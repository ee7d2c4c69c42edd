# One gtest executable for the simulator's unit tests: every test_*.cpp here.
file(GLOB sim_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(robocop_sim_tests ${sim_test_srcs})
target_link_libraries(robocop_sim_tests PRIVATE robocop_sim GTest::gtest_main)
target_compile_options(robocop_sim_tests PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_sim_tests PRIVATE
  ROBOCOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
# CLI tests run the real executable.
if(TARGET robocop)
  target_compile_definitions(robocop_sim_tests PRIVATE ROBOCOP_EXE="$<TARGET_FILE:robocop>")
  add_dependencies(robocop_sim_tests robocop)
endif()
gtest_discover_tests(robocop_sim_tests DISCOVERY_TIMEOUT 60)
