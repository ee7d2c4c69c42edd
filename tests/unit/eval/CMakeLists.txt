# Unit and CLI tests of `robocop eval` (src/eval, apps/cmd_eval.cpp): every test_*.cpp here.
file(GLOB eval_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(robocop_eval_tests ${eval_test_srcs})
target_link_libraries(robocop_eval_tests PRIVATE robocop_eval GTest::gtest_main)
target_compile_options(robocop_eval_tests PRIVATE ${ROBOCOP_WARNINGS})
# CLI tests run the real executable.
if(TARGET robocop)
  target_compile_definitions(robocop_eval_tests PRIVATE ROBOCOP_EXE="$<TARGET_FILE:robocop>")
  add_dependencies(robocop_eval_tests robocop)
endif()
gtest_discover_tests(robocop_eval_tests DISCOVERY_TIMEOUT 60)
