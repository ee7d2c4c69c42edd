# The robot's brain: line followers, the mission, the fire interlock, tracking,
# odometry. Depends on robot/ and vision/ only: never on the simulator
# (tests/CMakeLists.txt checks both the includes and the link).
robocop_add_library(robocop_control ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_control PUBLIC robocop_vision robocop_robot robocop_common ${OpenCV_LIBS})
