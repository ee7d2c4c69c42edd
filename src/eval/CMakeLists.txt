# Evaluation at scale (`robocop eval`): seeded sweeps, worker pool, aggregation by
# darkness, shard files and their merge. Runs come through a callback, so this
# library knows nothing about which controllers exist (apps/ provides them).
robocop_add_library(robocop_eval ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_eval PUBLIC robocop_sim robocop_control robocop_stereo robocop_report)
find_package(Threads REQUIRED)
target_link_libraries(robocop_eval PUBLIC Threads::Threads)
