#include "report/recorder.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "config/atomic_file.h"

namespace robocop::report {

namespace fs = std::filesystem;

namespace {

constexpr int kSheetBorder_px = 4;  // between the contact sheet's tiles

cv::Mat contact_sheet(const std::vector<cv::Mat>& frames) {
  std::vector<cv::Mat> picked;
  const size_t n = std::min<size_t>(kSheetTiles, frames.size());
  for (size_t i = 0; i < n; ++i) picked.push_back(frames[i * frames.size() / n]);
  const int w = picked[0].cols, h = picked[0].rows, b = kSheetBorder_px;
  const int rows = static_cast<int>((picked.size() + kSheetColumns - 1) / kSheetColumns);
  cv::Mat sheet(rows * (h + b) + b, kSheetColumns * (w + b) + b, CV_8UC3, cv::Scalar(30, 30, 30));
  for (size_t i = 0; i < picked.size(); ++i) {
    const int r = static_cast<int>(i) / kSheetColumns, c = static_cast<int>(i) % kSheetColumns;
    picked[i].copyTo(sheet(cv::Rect(b + c * (w + b), b + r * (h + b), w, h)));
  }
  return sheet;
}

std::string frame_name(std::int64_t index, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld%s", static_cast<long long>(index), ext);
  return name;
}

void make_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the folder " + dir.string() + ": " + ec.message());
}

}  // namespace

Recorder::Recorder(RecorderOptions options) : options_(std::move(options)) {
  make_folder(options_.dir);
  make_folder(path("thumbs"));
  if (options_.frame_png_every > 0) make_folder(path("frames"));
  ticks_ = std::make_unique<StreamFile>(path("ticks.jsonl"));
  events_log_ = std::make_unique<StreamFile>(path("events.jsonl"));
}

Recorder::~Recorder() = default;  // unfinished: the logs and the video delete their temporary files

std::string Recorder::path(const std::string& name) const { return (fs::path(options_.dir) / name).string(); }

void Recorder::tick(std::string_view json_line) { ticks_->line(json_line); }

void Recorder::frame(double /*time_s*/, const cv::Mat& raw, const cv::Mat& annotated) {
  if (options_.frame_png_every > 0 && frames_ % options_.frame_png_every == 0) {
    write_image_atomically(path("frames/" + frame_name(frames_, ".png")), raw);
    ++pngs_;
  }
  if (options_.video) {
    if (!video_) video_ = std::make_unique<VideoFile>(path("video.avi"), options_.frame_rate_hz);
    video_->write(annotated);
  }
  if (frames_ % kSheetEvery == 0) sheet_.push_back(raw.clone());
  last_annotated_ = annotated;
  ++frames_;
}

std::string Recorder::thumbnail() {
  const std::int64_t index = frames_ - 1;
  if (index == last_thumb_frame_) return last_thumb_;
  if (last_annotated_.empty() || thumbs_ >= kMaxThumbnails) return {};
  const double f = static_cast<double>(kThumbWidth_px) / last_annotated_.cols;
  cv::Mat small;
  cv::resize(last_annotated_, small, cv::Size(), f, f, cv::INTER_AREA);
  const std::string name = "thumbs/" + frame_name(index, ".jpg");
  write_image_atomically(path(name), small);
  ++thumbs_;
  last_thumb_frame_ = index;
  last_thumb_ = name;
  return name;
}

const Event& Recorder::event(Event e) {
  if (e.thumbnail) {
    e.thumb = thumbnail();
    if (!e.thumb.empty()) e.frame = last_thumb_frame_;
  }
  if (e.frame < 0 && frames_ > 0) e.frame = frames_ - 1;
  nlohmann::ordered_json j = {{"t", e.time_s}, {"kind", e.kind}, {"text", e.text}};
  if (e.frame >= 0) j["frame"] = e.frame;
  if (!e.thumb.empty()) j["thumb"] = e.thumb;
  for (const auto& [k, v] : e.fields.items()) j[k] = v;
  events_log_->line(j.dump());
  events_.push_back(std::move(e));
  return events_.back();
}

void Recorder::image(const std::string& name, const cv::Mat& bgr) {
  write_image_atomically(path(name), bgr);
  written_.push_back(path(name));
}

void Recorder::json(const std::string& name, const nlohmann::json& j) {
  config::write_file_atomically(path(name), j.dump(2) + "\n");
  written_.push_back(path(name));
}

std::vector<std::string> Recorder::finish(ReportContent content) {
  ticks_->commit();
  events_log_->commit();
  content.files.insert(content.files.begin(), {{"ticks.jsonl", "one JSON object per control tick"},
                                               {"events.jsonl", "one JSON object per event, in time order"}});
  if (video_) {
    video_->finish();
    content.files.insert(content.files.begin(), {"video.avi", "every annotated camera frame (MJPG)"});
    written_.push_back(path("video.avi"));
  }
  if (!sheet_.empty()) {
    write_image_atomically(path("contact_sheet.png"), contact_sheet(sheet_));
    content.camera.push_back({"contact_sheet.png", "Camera frames spread over the run, as the robot saw them"});
    written_.push_back(path("contact_sheet.png"));
  }
  if (pngs_ > 0)
    content.files.push_back({"frames/", std::to_string(pngs_) + " raw camera frames (PNG), every " +
                                            std::to_string(options_.frame_png_every) + "th"});
  content.events = events_;
  config::write_file_atomically(path("report.html"), render_report_html(content));
  std::vector<std::string> out = {ticks_->path(), events_log_->path()};
  out.insert(out.end(), written_.begin(), written_.end());
  if (thumbs_ > 0) out.push_back(path("thumbs") + "/ (" + std::to_string(thumbs_) + " JPEG)");
  if (pngs_ > 0) out.push_back(path("frames") + "/ (" + std::to_string(pngs_) + " PNG)");
  out.push_back(path("report.html"));
  return out;
}

}  // namespace robocop::report
