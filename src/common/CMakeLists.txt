robocop_add_library(robocop_common ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_common PUBLIC ${OpenCV_LIBS})
