# The mission on the real robot: the camera's thread, the robot over its link
# (faults, reconnection, firmware resets) and the control loop. Depends on the
# brain (control/) and io/; never on the simulator (tests/CMakeLists.txt checks
# the link, tests/layering.sh the includes).
robocop_add_library(robocop_run ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_run PUBLIC robocop_control robocop_io robocop_robot robocop_common ${OpenCV_LIBS} Threads::Threads)
