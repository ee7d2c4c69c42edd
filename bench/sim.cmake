# Simulator benchmarks: rendering speed and whole missions vs real time.
add_executable(bench_sim ${CMAKE_CURRENT_LIST_DIR}/bench_render.cpp ${CMAKE_CURRENT_LIST_DIR}/bench_mission.cpp)
target_link_libraries(bench_sim PRIVATE robocop_sim benchmark::benchmark_main)
target_compile_options(bench_sim PRIVATE ${ROBOCOP_WARNINGS})
