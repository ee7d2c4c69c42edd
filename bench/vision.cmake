# Vision benchmarks: our fused perception vs the usual OpenCV chain, same frames.
add_executable(bench_perception ${CMAKE_CURRENT_LIST_DIR}/bench_perception.cpp)
target_link_libraries(bench_perception PRIVATE robocop_vision robocop_sim benchmark::benchmark)
target_compile_options(bench_perception PRIVATE ${ROBOCOP_WARNINGS})
