# Stereo ranging of a frame pair beside perceiving the two frames alone.
add_executable(bench_stereo ${CMAKE_CURRENT_LIST_DIR}/bench_stereo.cpp)
target_link_libraries(bench_stereo PRIVATE robocop_eval robocop_stereo benchmark::benchmark)
target_compile_options(bench_stereo PRIVATE ${ROBOCOP_WARNINGS})
