robocop_add_library(robocop_sim ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_sim PUBLIC robocop_robot robocop_config robocop_common yaml-cpp nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_compile_options(robocop_sim PRIVATE -fno-math-errno)
include(${CMAKE_CURRENT_SOURCE_DIR}/default_arena.cmake)
