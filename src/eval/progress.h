// A progress display for long sweeps, written to a stream that is never
// stdout (the results go there).
//
// On a terminal (isatty) it redraws one line in place:
//   eval [##########----------]  50/100 runs  12 s
// and ends it with a newline when the sweep completes. On anything else (a log
// file, a pipe, a CI console) it prints one plain line at each 10 % step:
//   eval: 50% (50/100 runs, 12 s)
// Mode off prints nothing. update() is not thread-safe by itself; the worker
// pool serialises its calls. Elapsed time here is wall-clock and informative
// only; it never reaches the results.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>

namespace robocop::eval {

class Progress {
public:
  enum class Mode { Off, Terminal, Lines };

  // Auto mode: Terminal if `out` is a terminal, else Lines.
  static Mode detect(std::FILE* out);

  Progress(std::FILE* out, Mode mode, std::size_t total);
  void update(std::size_t done);

private:
  std::FILE* out_;
  Mode mode_;
  std::size_t total_;
  int last_step_ = 0;       // Lines: last 10 % step printed
  int last_width_ = -1;     // Terminal: last bar fill drawn
  std::size_t last_done_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace robocop::eval
