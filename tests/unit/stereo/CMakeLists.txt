# One gtest executable for stereo: every test_*.cpp here. robocop_sim renders
# the chessboard pairs and arena frames the tests range (tests only: the
# stereo library itself never links the simulator).
file(GLOB stereo_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_stereo ${stereo_test_srcs})
target_link_libraries(test_stereo PRIVATE robocop_stereo robocop_sim GTest::gtest_main)
target_compile_options(test_stereo PRIVATE ${ROBOCOP_WARNINGS})
target_include_directories(test_stereo PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(TARGET robocop)
  target_compile_definitions(test_stereo PRIVATE ROBOCOP_EXE="$<TARGET_FILE:robocop>")
  add_dependencies(test_stereo robocop)
endif()
gtest_discover_tests(test_stereo DISCOVERY_TIMEOUT 60)
# test_stereo_eval.cpp runs the simulator's measurement (eval/stereo_eval.h) on a few scenes.
target_link_libraries(test_stereo PRIVATE robocop_eval)
