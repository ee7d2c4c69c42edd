# Header-only helpers shared by every library: errors, deterministic RNG, 2-D vectors.
add_library(robocop_common INTERFACE)
target_include_directories(robocop_common INTERFACE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(robocop_common INTERFACE ${OpenCV_LIBS})
