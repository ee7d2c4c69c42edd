robocop_add_library(robocop_vision ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_vision PUBLIC robocop_robot robocop_config robocop_common ${OpenCV_LIBS} yaml-cpp)
