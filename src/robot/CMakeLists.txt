# The robot itself, free of any world: pose, description, noiseless kinematics,
# the controller contract. Depends on src/common only (checked by tests/CMakeLists.txt).
robocop_add_library(robocop_robot ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_robot PUBLIC robocop_common)
