file(GLOB vision_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_vision ${vision_test_srcs})
# robocop_sim renders the frames of test_sim_frames.cpp.
target_link_libraries(test_vision PRIVATE robocop_vision robocop_sim GTest::gtest_main)
target_compile_options(test_vision PRIVATE ${ROBOCOP_WARNINGS})
target_compile_definitions(test_vision PRIVATE ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_vision DISCOVERY_TIMEOUT 60)

# The calibration window, driven under Xvfb with xdotool (skipped when they are missing).
add_test(NAME vision_calibrate_gui
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_gui_test.sh $<TARGET_FILE:robocop>)
set_tests_properties(vision_calibrate_gui PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
add_test(NAME vision_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:robocop>)
set_tests_properties(vision_cli PROPERTIES TIMEOUT 60)
# test_camera_calibrate_cli.cpp runs the real executable.
if(TARGET robocop)
  target_compile_definitions(test_vision PRIVATE ROBOCOP_EXE="$<TARGET_FILE:robocop>")
  add_dependencies(test_vision robocop)
endif()
