robocop_add_library(robocop_stereo ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_stereo PUBLIC robocop_vision robocop_robot robocop_config robocop_common ${OpenCV_LIBS})
