# One gtest executable for src/control: every test_*.cpp here.
# ROBOCOP_CONTROL_TEST_PATTERNS (optional, a list of globs) narrows the set for
# a local build, e.g. -DROBOCOP_CONTROL_TEST_PATTERNS="test_line_*.cpp;test_pid.cpp".
set(ROBOCOP_CONTROL_TEST_PATTERNS "test_*.cpp" CACHE STRING "Globs of the control test sources")
set(control_test_srcs)
foreach(pattern ${ROBOCOP_CONTROL_TEST_PATTERNS})
  file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${pattern})
  list(APPEND control_test_srcs ${found})
endforeach()
list(REMOVE_DUPLICATES control_test_srcs)
add_executable(robocop_control_tests ${control_test_srcs})
target_link_libraries(robocop_control_tests PRIVATE robocop_control GTest::gtest_main)
target_compile_options(robocop_control_tests PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(robocop_control_tests PRIVATE ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(robocop_control_tests DISCOVERY_TIMEOUT 120)
