robocop_add_library(robocop_io ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_io PUBLIC robocop_protocol)
