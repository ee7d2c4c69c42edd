#include "apps/sim_session.h"

#include <chrono>
#include <cstdio>

#include "apps/sim_report_page.h"
#include "common/errors.h"
#include "report/frame_annotator.h"
#include "report/record_files.h"
#include "sim/run_json.h"
#include "sim/run_map.h"
#include "sim/scoring.h"

namespace robocop::cli {

namespace {

constexpr const char* kViewTitle = "robocop sim";

control::MissionController* as_mission(robot::Controller& c) { return dynamic_cast<control::MissionController*>(&c); }

std::string error_unit(robot::Controller& c) {
  const control::MissionController* m = as_mission(c);
  return m ? m->follower().error_unit() : "m";
}

report::Event truth_event(double t, const char* kind, std::string text, nlohmann::json fields) {
  report::Event e;
  e.time_s = t;
  e.kind = kind;
  e.text = std::move(text);
  e.fields = std::move(fields);
  e.thumbnail = true;
  return e;
}

const char* kind_name(sim::TargetKind k) { return k == sim::TargetKind::Criminal ? "criminal" : "hostage"; }

}  // namespace

void check_session(const SessionOptions& options) {
  if (!options.record_dir.empty()) report::check_record_folder(options.record_dir, "--record");
  if (options.view) {
    if (const std::string why = report::LiveView::display_problem(); !why.empty()) throw InputError("--view: " + why);
    if (!(options.view_speed >= 0)) throw InputError("--view-speed: expected 0 (as fast as it goes) or more");
  }
}

SimSession::SimSession(sim::Simulation& sim, robot::Controller& controller, SessionOptions options)
    : sim_(sim),
      supervised_(controller),
      mission_(as_mission(controller)),
      options_(std::move(options)),
      series_(error_unit(controller)),
      watch_(mission_, series_, sim.time_s()) {
  if (!options_.record_dir.empty()) {
    report::RecorderOptions ro;
    ro.dir = options_.record_dir;
    ro.frame_rate_hz = sim.world().arena().robot.camera.rate_hz;
    ro.frame_png_every = options_.frame_png_every;
    ro.video = options_.video;
    recorder_ = std::make_unique<report::Recorder>(ro);
  }
  if (options_.view)
    view_ = std::make_unique<report::LiveView>(report::LiveViewOptions{
        kViewTitle, options_.record_dir.empty() ? "." : options_.record_dir, options_.view_speed});
}

sim::RunResult SimSession::run(sim::Actuation& actuation) {
  const InterruptGuard guard;
  const auto start = std::chrono::steady_clock::now();
  sim::TickInfo info;
  while (sim_.tick(supervised_, actuation, info)) after_tick(info);
  sim::RunResult r = sim_.result();
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::string SimSession::status_text(double time_s) const {
  sim::Outcome o;
  const auto& targets = sim_.targets();
  for (size_t i = 0; i < targets.size(); ++i) {
    const bool down = sim_.target_states()[i] != sim::TargetState::Standing;
    if (targets[i].kind == sim::TargetKind::Criminal) ++o.criminals_total, o.criminals_down += down;
    else ++o.hostages_total, o.hostages_harmed += down;
  }
  o.collisions = collisions_;
  const int score = sim::score_run(sim_.world().arena().rules, o).total();
  const int rooms = static_cast<int>(sim_.world().arena().rooms.size());
  char s[128];
  std::snprintf(s, sizeof s, "t %.1f s   score %d   down %d/%d   room %d/%d", time_s, score, o.criminals_down,
                o.criminals_total, std::min(sim_.rooms_completed() + 1, rooms), rooms);
  return s;
}

void SimSession::show_frame(const sim::TickInfo& tick) {
  const cv::Mat& raw = sim_.last_frame();
  if (raw.empty()) return;
  const std::string state = mission_ ? control::MissionController::state_name(mission_->state()) : supervised_.name();
  const cv::Mat annotated = report::annotate_frame(raw, watch_.frame_overlay(state, status_text(tick.time_s)));
  if (recorder_) recorder_->frame(tick.time_s, raw, annotated);
  if (view_ && !quit_ && view_->show(annotated, tick.time_s) == report::ViewAction::Quit) {
    quit_ = true;
    supervised_.stop("stopped from the live view (q)");
  }
}

void SimSession::log(report::Event e) {
  if (recorder_) recorder_->event(std::move(e));
}

void SimSession::log_ground_truth(const sim::TickInfo& tick) {
  const double t = tick.time_s;
  const auto& flat = sim_.world().targets();
  if (tick.shot >= 0) {
    const sim::ShotRecord& s = sim_.record().shots[static_cast<size_t>(tick.shot)];
    nlohmann::json f = {{"shot", tick.shot}, {"to", {s.to_m.x, s.to_m.y}}};
    const std::string n = "shot " + std::to_string(tick.shot);
    if (s.hit_target >= 0) {
      const sim::FlatTarget& ft = flat[static_cast<size_t>(s.hit_target)];
      f["target"] = s.hit_target;
      const bool criminal = ft.target.kind == sim::TargetKind::Criminal;
      log(truth_event(t, criminal ? "hit" : "hostage_harmed",
                      n + " hit " + kind_name(ft.target.kind) + " " + std::to_string(s.hit_target) + " (room " +
                          std::to_string(ft.room) + ")",
                      f));
    } else {
      log(truth_event(t, "miss", n + (s.hit_wall ? " hit a wall" : " hit nothing"), f));
    }
  }
  if (tick.tackled >= 0) {
    const sim::FlatTarget& ft = flat[static_cast<size_t>(tick.tackled)];
    log(truth_event(t, "tackled", std::string("knocked over ") + kind_name(ft.target.kind) + " " +
                                      std::to_string(tick.tackled), {{"target", tick.tackled}}));
  }
  if (tick.collision) {
    ++collisions_;
    char at[64];
    std::snprintf(at, sizeof at, "touched a wall at (%.2f, %.2f) m", tick.pose.x_m, tick.pose.y_m);
    log(truth_event(t, "collision", at, {{"x", tick.pose.x_m}, {"y", tick.pose.y_m}}));
  }
  if (tick.room_completed >= 0)
    log(truth_event(t, "door", "left room " + std::to_string(tick.room_completed) + " through its exit door",
                    {{"room", tick.room_completed}}));
}

void SimSession::after_tick(const sim::TickInfo& tick) {
  const double t = tick.time_s;
  series_.commands(t, tick.command.left, tick.command.right);
  series_.latency_ms(t, supervised_.last_step_ms());
  if (tick.new_frame) show_frame(tick);  // before the events: their thumbnails show this frame
  for (report::Event& e : watch_.take_events()) log(std::move(e));
  log_ground_truth(tick);
  if (recorder_) recorder_->tick(tick_line(tick));
  watch_.end_tick(t);
}

std::string SimSession::tick_line(const sim::TickInfo& tick) const {
  std::string line = sim::tick_to_json_line(tick);
  line.pop_back();  // the closing brace: the session's fields follow
  if (mission_) line += std::string(",\"state\":\"") + control::MissionController::state_name(mission_->state()) + "\"";
  char extra[64];
  if (watch_.steered()) {
    std::snprintf(extra, sizeof extra, ",\"line_error\":%.17g", watch_.line_error());
    line += extra;
  }
  std::snprintf(extra, sizeof extra, ",\"step_ms\":%.4f}", supervised_.last_step_ms());
  return line + extra;
}

std::vector<std::string> SimSession::finish(const sim::RunResult& result, const RunDescription& description) {
  if (!recorder_) return {};
  report::Event end = truth_event(result.outcome.sim_time_s, supervised_.stopped() ? "stop" : "end", result.end_reason,
                                  {{"score", result.score.total()}});
  log(std::move(end));
  recorder_->image("map.png", sim::draw_run_map(sim_.world().arena(), result));
  nlohmann::json j = sim::result_to_json(result);
  j["targets"] = sim::targets_to_json(sim_.world().arena(), result.record);
  recorder_->json("result.json", j);
  return recorder_->finish(sim_report_content(sim_.world().arena(), result, description, series_.plots()));
}

}  // namespace robocop::cli
