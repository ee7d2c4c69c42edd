#include "eval/progress.h"

#include <unistd.h>

namespace robocop::eval {

Progress::Mode Progress::detect(std::FILE* out) {
  return ::isatty(::fileno(out)) ? Mode::Terminal : Mode::Lines;
}

Progress::Progress(std::FILE* out, Mode mode, std::size_t total)
    : out_(out), mode_(mode), total_(total), start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void Progress::update(std::size_t done) {
  if (mode_ == Mode::Off || total_ == 0 || done <= last_done_) return;
  last_done_ = done;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (mode_ == Mode::Lines) {
    const int step = static_cast<int>(done * 10 / total_);
    if (step <= last_step_) return;
    last_step_ = step;
    std::fprintf(out_, "eval: %d%% (%zu/%zu runs, %.0f s)\n", step * 10, done, total_, elapsed_s);
    std::fflush(out_);
    return;
  }
  constexpr int kWidth = 30;
  const int fill = static_cast<int>(done * kWidth / total_);
  const bool last = done == total_;
  // Redraw when the bar grows, at most every 0.2 s otherwise, and at the end.
  if (!last && fill == last_width_ && now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_width_ = fill;
  last_draw_ = now;
  char bar[kWidth + 1];
  for (int k = 0; k < kWidth; ++k) bar[k] = k < fill ? '#' : '-';
  bar[kWidth] = '\0';
  std::fprintf(out_, "\reval [%s] %zu/%zu runs  %.0f s", bar, done, total_, elapsed_s);
  if (last) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace robocop::eval
