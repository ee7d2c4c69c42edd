// `robocop sim --record DIR`: what a run leaves on disk.
//
//   DIR/map.png          top-down map with trajectory, shots, outcomes, score
//   DIR/ticks.jsonl      one JSON line per physics tick (run_json.h)
//   DIR/frames/NNNNNN.png  every `frame_every`-th camera frame (0 = none)
//   DIR/frames.avi       all camera frames as MJPG video (if `video`)
//   DIR/contact_sheet.png  up to 12 frames spread over the run, tiled
//   DIR/result.json      the --json object
// The folder is created if missing; files are written to temporary names and
// renamed into place when complete, so a reader never sees half a file.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "sim/simulation.h"

namespace robocop::sim {

struct RecordOptions {
  std::string dir;
  int frame_every = 15;   // save every Nth camera frame as PNG (0: none)
  bool video = false;     // also write frames.avi (MJPG)
};

class RunRecorder {
public:
  // Throws std::runtime_error if the folder cannot be created or written.
  explicit RunRecorder(RecordOptions options);
  ~RunRecorder();

  void on_tick(const TickInfo& tick, const Simulation& sim);
  // Writes the map, the contact sheet and result.json; returns the paths written.
  std::vector<std::string> finish(const Simulation& sim, const RunResult& result);

private:
  RecordOptions options_;
  std::FILE* log_ = nullptr;
  std::string log_tmp_;
  std::int64_t frames_seen_ = 0;
  int pngs_written_ = 0;
  std::vector<cv::Mat> sheet_candidates_;  // every 30th frame; thinned at the end
  std::unique_ptr<cv::VideoWriter> video_;
  std::string video_tmp_;
};

}  // namespace robocop::sim
