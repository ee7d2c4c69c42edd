#include "apps/run_session.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "common/errors.h"
#include "report/frame_annotator.h"
#include "report/record_files.h"

namespace robocop::cli {

namespace {

constexpr const char* kViewTitle = "robocop run";
// odometry.png: a square picture with a margin, the path scaled to fit and a
// 0.5 m grid (the arena's tiles are of that order).
constexpr int kPathImage_px = 480;
constexpr int kPathMargin_px = 30;
constexpr double kGrid_m = 0.5;
constexpr double kMinSpan_m = 1.0;  // a robot that stood still is not drawn at 1000 px a metre

control::MissionController* as_mission(robot::Controller& c) { return dynamic_cast<control::MissionController*>(&c); }

std::string fmt(const char* format, double v) {
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

cv::Mat draw_path(const std::vector<std::pair<double, double>>& path) {
  cv::Mat img(kPathImage_px, kPathImage_px, CV_8UC3, cv::Scalar(255, 255, 255));
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  for (const auto& [x, y] : path) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  const double span = std::max({x1 - x0, y1 - y0, kMinSpan_m});
  const double scale = (kPathImage_px - 2 * kPathMargin_px) / span;
  const auto px = [&](double x, double y) {  // +y up
    return cv::Point(static_cast<int>(kPathMargin_px + (x - x0) * scale),
                     static_cast<int>(kPathImage_px - kPathMargin_px - (y - y0) * scale));
  };
  for (double g = std::floor(x0 / kGrid_m) * kGrid_m; g <= x0 + span; g += kGrid_m)
    cv::line(img, px(g, y0), px(g, y0 + span), cv::Scalar(225, 225, 225));
  for (double g = std::floor(y0 / kGrid_m) * kGrid_m; g <= y0 + span; g += kGrid_m)
    cv::line(img, px(x0, g), px(x0 + span, g), cv::Scalar(225, 225, 225));
  for (std::size_t i = 1; i < path.size(); ++i)
    cv::line(img, px(path[i - 1].first, path[i - 1].second), px(path[i].first, path[i].second), cv::Scalar(180, 90, 20), 2,
             cv::LINE_AA);
  cv::circle(img, px(0, 0), 6, cv::Scalar(0, 160, 0), -1, cv::LINE_AA);
  if (!path.empty()) cv::circle(img, px(path.back().first, path.back().second), 6, cv::Scalar(0, 0, 200), -1, cv::LINE_AA);
  cv::putText(img, "odometry from the start (green) to the end (red); grid 0.5 m", {8, 18}, cv::FONT_HERSHEY_SIMPLEX,
              0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  return img;
}

}  // namespace

void RunSession::check(const RunSessionOptions& options) {
  if (!options.record_dir.empty()) report::check_record_folder(options.record_dir, "--record");
  if (options.view)
    if (const std::string why = report::LiveView::display_problem(); !why.empty()) throw InputError("--view: " + why);
}

RunSession::RunSession(robot::Controller& controller, const robot::RobotDescription& robot, RunSessionOptions options)
    : mission_(as_mission(controller)),
      robot_(robot),
      series_(mission_ ? mission_->follower().error_unit() : "m", "capture to command [ms]"),
      watch_(mission_, series_, 0.0) {
  if (!options.record_dir.empty()) {
    report::RecorderOptions ro;
    ro.dir = options.record_dir;
    ro.frame_rate_hz = robot.camera.rate_hz;
    recorder_ = std::make_unique<report::Recorder>(ro);
  }
  if (options.view)  // frames come in real time: the view does not pace them
    view_ = std::make_unique<report::LiveView>(
        report::LiveViewOptions{kViewTitle, options.record_dir.empty() ? "." : options.record_dir, 0.0});
}

std::string RunSession::state_name() const {
  return mission_ ? control::MissionController::state_name(mission_->state()) : "controller";
}

void RunSession::show_frame(const run::StepRecord& s) {
  ++frames_;
  const std::string status = fmt("t %.1f s", s.time_s) + fmt("   latency %.1f ms", s.latency_s * 1e3) +
                             "   frame " + std::to_string(frames_);
  const cv::Mat annotated = report::annotate_frame(*s.frame, watch_.frame_overlay(state_name(), status));
  if (recorder_) recorder_->frame(s.time_s, *s.frame, annotated);
  if (view_ && !quit_ && view_->show(annotated, s.time_s) == report::ViewAction::Quit) quit_ = true;
}

std::string RunSession::tick_line(const run::StepRecord& s) const {
  nlohmann::json j = {{"t", s.time_s}, {"left", s.command.left}, {"right", s.command.right}, {"fire", s.command.fire},
                      {"sensors", s.sensors}, {"new_frame", s.capture_steady_s > 0}, {"state", state_name()}};
  if (s.latency_s >= 0) j["latency_ms"] = s.latency_s * 1e3;
  if (watch_.steered()) j["line_error"] = watch_.line_error();
  if (mission_) j["odometry"] = {mission_->odometry().pose().x_m, mission_->odometry().pose().y_m};
  return j.dump();
}

void RunSession::step(const run::StepRecord& s) {
  last_t_ = s.time_s;
  series_.commands(s.time_s, s.command.left, s.command.right);
  if (s.latency_s >= 0) series_.latency_ms(s.time_s, s.latency_s * 1e3);
  if (mission_) path_.emplace_back(mission_->odometry().pose().x_m, mission_->odometry().pose().y_m);
  if (s.frame && s.capture_steady_s > 0) show_frame(s);  // before the events: their thumbnails show this frame
  for (report::Event& e : watch_.take_events())
    if (recorder_) recorder_->event(std::move(e));
  if (recorder_) recorder_->tick(tick_line(s));
  watch_.end_tick(s.time_s);
}

void RunSession::loop_event(const std::string& what) {
  if (!recorder_) return;
  report::Event e;
  e.time_s = last_t_;
  e.kind = what.rfind("run ends", 0) == 0 ? "end" : what.rfind("robot stopped", 0) == 0 ? "stop" : "fault";
  e.text = what;
  e.thumbnail = true;
  recorder_->event(std::move(e));
}

std::vector<std::string> RunSession::finish(const run::RunReport& r, const nlohmann::json& summary,
                                            const std::string& camera, const std::string& link) {
  if (!recorder_) return {};
  recorder_->image("odometry.png", draw_path(path_));
  recorder_->json("result.json", summary);
  report::ReportContent c;
  c.title = "robocop run: " + camera;
  c.verdict = r.end_reason + fmt(" after %.1f s", r.duration_s);
  c.summary.push_back({"Run",
                       {{"camera", camera},
                        {"link", link},
                        {"ended", r.end_reason},
                        {"duration", fmt("%.1f s", r.duration_s)},
                        {"frames stepped / captured / dropped", std::to_string(r.frames) + " / " +
                                                                    std::to_string(r.frames_captured) + " / " +
                                                                    std::to_string(r.frames_dropped)},
                        {"commands / shots", std::to_string(r.channel.commands) + " / " + std::to_string(r.channel.shots)}}});
  c.summary.push_back({"Latency and faults",
                       {{"capture to command", fmt("median %.1f ms", r.latency_median_s * 1e3) +
                                                   fmt(", p99 %.1f ms", r.latency_p99_s * 1e3)},
                        {"link drops / reconnects", std::to_string(r.channel.link_drops) + " / " +
                                                        std::to_string(r.channel.reconnects)},
                        {"firmware resets", std::to_string(r.channel.firmware_resets)},
                        {"camera stalls", std::to_string(r.camera_stalls)},
                        {"loop stalls", std::to_string(r.loop_stalls) + fmt(" (longest %.0f ms)", r.longest_stall_s * 1e3)}}});
  c.figures.push_back({"odometry.png", "The path by the mission's odometry (no ground truth on a real robot)"});
  c.plots = series_.plots();
  c.t_end_s = last_t_;
  return recorder_->finish(std::move(c));
}

}  // namespace robocop::cli
