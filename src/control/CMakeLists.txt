robocop_add_library(robocop_control ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_control PUBLIC robocop_vision robocop_sim robocop_common ${OpenCV_LIBS})
