// A recorded run, in one folder, for any world: the simulator's `--record`
// and a real robot's run write through the same Recorder.
//
//   DIR/video.avi          every annotated camera frame (MJPG, at the camera's rate)
//   DIR/ticks.jsonl        one JSON object per control tick (the caller's lines)
//   DIR/events.jsonl       one JSON object per event (series.h: t, kind, text, frame, thumb, fields)
//   DIR/thumbs/NNNNNN.jpg  the annotated frame of each event that asked for one
//   DIR/frames/NNNNNN.png  every frame_png_every-th raw camera frame (0: none)
//   DIR/contact_sheet.png  twelve raw frames spread over the run
//   DIR/report.html        the report (html_report.h): the caller's summary,
//                          figures and plots, with this recorder's events and files
//   and any image or JSON file the caller adds (the simulator: map.png, result.json).
//
// Every file is whole: images and JSON are written to a temporary name and
// renamed (record_files.h); the logs and the video grow under NAME.tmp and
// are renamed by finish(). The video is encoded on a thread of its own
// (video_file.h): frame() costs the loop a copy into a queue. A Recorder destroyed before finish() (the run
// failed, or was interrupted) deletes its temporary files: the folder then
// holds only complete files. Frame indices count camera frames from 0.
// Not thread-safe: one run's loop calls it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "report/html_report.h"
#include "report/record_files.h"
#include "report/series.h"
#include "report/video_file.h"

namespace robocop::report {

inline constexpr int kThumbWidth_px = 240;      // event thumbnails: the frame's labels still legible
inline constexpr int kMaxThumbnails = 300;      // a long run's report stays a few MB
inline constexpr int kSheetEvery = 30;          // a contact-sheet candidate every 30th frame (1 s at 30 Hz)
inline constexpr int kSheetTiles = 12, kSheetColumns = 4;

struct RecorderOptions {
  std::string dir;
  double frame_rate_hz = 30.0;  // the video's rate: the camera's
  int frame_png_every = 0;      // save every Nth raw frame as frames/NNNNNN.png (0: none)
  bool video = true;            // write video.avi
};

class Recorder {
public:
  // Creates the folder (and frames/, thumbs/) and opens the logs; throws
  // std::runtime_error naming what cannot be written.
  explicit Recorder(RecorderOptions options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // One line of ticks.jsonl (a JSON object, no newline).
  void tick(std::string_view json_line);
  // A camera frame: `raw` as captured, `annotated` as drawn (annotate_frame());
  // the recorder keeps `annotated` (shares its pixels) for the next events' thumbnails.
  void frame(double time_s, const cv::Mat& raw, const cv::Mat& annotated);
  // One line of events.jsonl; an event with `thumbnail` gets the latest
  // annotated frame as a thumbnail (at most kMaxThumbnails; events of one
  // frame share one). Returns the event as logged (frame and thumb set).
  const Event& event(Event e);
  // DIR/name, written whole now (PNG or JPEG by the extension; JSON).
  void image(const std::string& name, const cv::Mat& bgr);
  void json(const std::string& name, const nlohmann::json& j);

  // Closes the logs and the video, writes contact_sheet.png and report.html
  // (`content` plus the events and the files recorded); returns every path written.
  std::vector<std::string> finish(ReportContent content);

  const std::string& dir() const { return options_.dir; }
  std::int64_t frames() const { return frames_; }
  const std::vector<Event>& events() const { return events_; }

private:
  std::string path(const std::string& name) const;
  std::string thumbnail();

  RecorderOptions options_;
  std::unique_ptr<StreamFile> ticks_, events_log_;
  std::unique_ptr<VideoFile> video_;
  std::int64_t frames_ = 0;
  int pngs_ = 0;
  cv::Mat last_annotated_;
  std::int64_t last_thumb_frame_ = -1;
  std::string last_thumb_;
  int thumbs_ = 0;
  std::vector<cv::Mat> sheet_;
  std::vector<Event> events_;
  std::vector<std::string> written_;
};

}  // namespace robocop::report
