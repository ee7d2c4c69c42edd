#include "sim/run_recorder.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/map_draw.h"
#include "sim/run_json.h"

namespace robocop::sim {

namespace fs = std::filesystem;

namespace {
void write_png_atomic(const std::string& path, const cv::Mat& img) {
  const std::string tmp = path + ".tmp.png";
  if (!cv::imwrite(tmp, img)) throw std::runtime_error("cannot write " + tmp);
  fs::rename(tmp, path);
}

cv::Mat contact_sheet(const std::vector<cv::Mat>& frames) {
  if (frames.empty()) return {};
  constexpr int kMax = 12, kCols = 4;
  std::vector<cv::Mat> picked;
  const size_t n = std::min<size_t>(kMax, frames.size());
  for (size_t i = 0; i < n; ++i) picked.push_back(frames[i * frames.size() / n]);
  const int w = picked[0].cols, h = picked[0].rows;
  const int rows = static_cast<int>((picked.size() + kCols - 1) / kCols);
  cv::Mat sheet(rows * (h + 4) + 4, kCols * (w + 4) + 4, CV_8UC3, cv::Scalar(30, 30, 30));
  for (size_t i = 0; i < picked.size(); ++i) {
    const int r = static_cast<int>(i) / kCols, c = static_cast<int>(i) % kCols;
    picked[i].copyTo(sheet(cv::Rect(4 + c * (w + 4), 4 + r * (h + 4), w, h)));
  }
  return sheet;
}
}  // namespace

RunRecorder::RunRecorder(RecordOptions options) : options_(std::move(options)) {
  std::error_code ec;
  fs::create_directories(options_.dir, ec);
  if (ec) throw std::runtime_error("cannot create folder " + options_.dir + ": " + ec.message());
  if (options_.frame_every > 0) {
    fs::create_directories(fs::path(options_.dir) / "frames", ec);
    if (ec) throw std::runtime_error("cannot create " + options_.dir + "/frames: " + ec.message());
  }
  log_tmp_ = (fs::path(options_.dir) / "ticks.jsonl.tmp").string();
  log_ = std::fopen(log_tmp_.c_str(), "w");
  if (!log_) throw std::runtime_error("cannot write " + log_tmp_);
}

RunRecorder::~RunRecorder() {
  if (log_) std::fclose(log_);
}

void RunRecorder::on_tick(const TickInfo& tick, const Simulation& sim) {
  const std::string line = tick_to_json_line(tick);
  std::fputs(line.c_str(), log_);
  std::fputc('\n', log_);
  if (!tick.new_frame) return;
  const cv::Mat& frame = sim.last_frame();
  if (options_.frame_every > 0 && frames_seen_ % options_.frame_every == 0) {
    char name[32];
    std::snprintf(name, sizeof name, "%06lld.png", static_cast<long long>(frames_seen_));
    if (!cv::imwrite((fs::path(options_.dir) / "frames" / name).string(), frame))
      throw std::runtime_error("cannot write frames to " + options_.dir + "/frames");
    ++pngs_written_;
  }
  if (options_.video) {
    if (!video_) {
      video_tmp_ = (fs::path(options_.dir) / "frames.tmp.avi").string();
      video_ = std::make_unique<cv::VideoWriter>(video_tmp_, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                                                 sim.world().arena().robot.camera.rate_hz, frame.size());
      if (!video_->isOpened()) throw std::runtime_error("cannot open video writer for " + video_tmp_);
    }
    video_->write(frame);
  }
  if (frames_seen_ % 30 == 0) sheet_candidates_.push_back(frame.clone());
  ++frames_seen_;
}

std::vector<std::string> RunRecorder::finish(const Simulation& sim, const RunResult& result) {
  std::vector<std::string> written;
  const fs::path dir(options_.dir);
  std::fclose(log_);
  log_ = nullptr;
  fs::rename(log_tmp_, dir / "ticks.jsonl");
  written.push_back((dir / "ticks.jsonl").string());

  MapOverlay overlay;
  overlay.trajectory = result.record.trajectory;
  overlay.shots = result.record.shots;
  overlay.target_states = result.record.target_states;
  overlay.collisions_m = result.record.collisions_m;
  char caption[256];
  std::snprintf(caption, sizeof caption, "score %d  criminals %d/%d  hostages harmed %d  collisions %d  %s at %.1f s",
                result.score.total(), result.outcome.criminals_down, result.outcome.criminals_total,
                result.outcome.hostages_harmed, result.outcome.collisions, result.end_reason.c_str(),
                result.outcome.sim_time_s);
  overlay.caption = caption;
  write_png_atomic((dir / "map.png").string(), draw_map(sim.world().arena(), &overlay));
  written.push_back((dir / "map.png").string());

  if (!sheet_candidates_.empty()) {
    write_png_atomic((dir / "contact_sheet.png").string(), contact_sheet(sheet_candidates_));
    written.push_back((dir / "contact_sheet.png").string());
  }
  if (pngs_written_ > 0) written.push_back((dir / "frames").string() + "/ (" + std::to_string(pngs_written_) + " PNG)");
  if (video_) {
    video_->release();
    fs::rename(video_tmp_, dir / "frames.avi");
    written.push_back((dir / "frames.avi").string());
  }
  {
    const std::string tmp = (dir / "result.json.tmp").string();
    std::ofstream out(tmp);
    nlohmann::json j = result_to_json(result);
    j["targets"] = targets_to_json(sim.world().arena(), result.record);
    out << j.dump(2) << "\n";
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out.close();
    fs::rename(tmp, dir / "result.json");
    written.push_back((dir / "result.json").string());
  }
  return written;
}

}  // namespace robocop::sim
