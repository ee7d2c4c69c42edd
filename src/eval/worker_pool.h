// A fixed pool of worker threads that pulls task indices 0..count-1 from a
// shared counter until none are left.
//
// Each task writes only its own result slot (the caller's job), so results
// come out by index and do not depend on the number of workers or on which
// worker ran what. `on_done(done)` is called after each task, serialised (one
// call at a time) with the number of tasks finished so far — for progress.
// If tasks throw, the workers stop taking new tasks, and once all have
// stopped the exception of the lowest-indexed failed task is rethrown (so the
// reported error does not depend on scheduling when the same task always fails).
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>

namespace robocop::eval {

// jobs >= 1 (clamped to count); jobs == 1 runs on one worker thread all the same.
// Once `*stop` is true (set from a signal handler, say) no worker starts a new
// task; tasks already running finish. The caller tells which ran by what
// their slots hold.
void run_indexed(std::size_t count, int jobs, const std::function<void(std::size_t)>& task,
                 const std::function<void(std::size_t done)>& on_done = {},
                 const std::atomic<bool>* stop = nullptr);

}  // namespace robocop::eval
