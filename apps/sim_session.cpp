#include "apps/sim_session.h"

#include <chrono>
#include <cstdio>

#include "apps/sim_report.h"
#include "common/errors.h"
#include "report/frame_annotator.h"
#include "report/record_files.h"
#include "sim/run_json.h"
#include "sim/run_map.h"
#include "sim/scoring.h"

namespace robocop::cli {

namespace {

constexpr double kGaugeFullScale_m = 0.03;    // two sensor spacings: the sensors follower's "lost" error
constexpr double kGaugeFullScaleOther = 1.0;  // half-widths (tutorial), radians (door)
constexpr const char* kViewTitle = "robocop sim";

std::string error_unit(robot::Controller& c) {
  const auto* m = dynamic_cast<const control::MissionController*>(&c);
  return m ? m->follower().error_unit() : "m";
}

std::string track_text(int track) { return track >= 0 ? "track " + std::to_string(track) : std::string("?"); }

// The mission's event as logged: which get a thumbnail, and a line for people.
report::Event mission_event(const control::MissionEvent& e) {
  using K = control::MissionEventKind;
  report::Event r;
  r.time_s = e.time_s;
  r.kind = control::to_string(e.kind);
  r.fields["state"] = e.state;
  if (e.track >= 0) r.fields["track"] = e.track;
  if (!e.detail.empty()) r.fields["detail"] = e.detail;
  const std::string tr = track_text(e.track);
  const std::string detail = e.detail.empty() ? "" : " (" + e.detail + ")";
  switch (e.kind) {
    case K::State: r.text = std::string("state ") + e.state; break;
    case K::Engage: r.text = "engages " + tr + detail; break;
    case K::Fire: r.text = "fires at " + tr + " " + e.detail, r.thumbnail = true; break;
    case K::Tackle: r.text = "charges " + tr + " " + e.detail, r.thumbnail = true; break;
    case K::Refused: r.text = "interlock refused " + tr + ": " + e.detail, r.thumbnail = true; break;
    case K::LostSight: r.text = "lost " + tr + " from view while aiming", r.thumbnail = true; break;
    case K::GaveUp: r.text = "gave up aiming at " + tr + detail, r.thumbnail = true; break;
    case K::Neutralised: r.text = "saw " + tr + " down"; break;
    case K::Abandoned: r.text = "abandoned " + tr + detail, r.thumbnail = true; break;
    case K::Halt:
      r.kind = "fault";
      r.text = "halted: " + e.detail;
      r.thumbnail = true;
      break;
  }
  return r;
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
    : sim_(sim), supervised_(controller), options_(std::move(options)), series_(error_unit(controller)) {
  mission_ = dynamic_cast<control::MissionController*>(&controller);
  if (mission_) {
    mission_->set_observer(this);
    const char* state = control::MissionController::state_name(mission_->state());
    pending_.push_back(mission_event({control::MissionEventKind::State, sim.time_s(), state, -1, {}}));
  }
  const bool metres = series_.plotted_unit() == "mm";
  overlay_.line_full_scale = metres ? series_.plotted(kGaugeFullScale_m) : kGaugeFullScaleOther;
  overlay_.line_error_unit = series_.plotted_unit();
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

SimSession::~SimSession() {
  if (mission_) mission_->set_observer(nullptr);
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

void SimSession::on_event(const control::MissionEvent& e) { pending_.push_back(mission_event(e)); }

void SimSession::on_frame(const control::MissionFrame& f) {
  overlay_.targets.assign(f.targets.begin(), f.targets.end());
  overlay_.aimed = f.aimed ? static_cast<int>(f.aimed - f.targets.data()) : -1;
  if (f.line_mask) f.line_mask->copyTo(overlay_.line_mask);
  int criminals = 0, hostages = 0;
  for (const vision::Target& t : f.targets) (t.kind == vision::ColourClass::Criminal ? criminals : hostages)++;
  series_.detections(f.time_s, criminals, hostages);
}

void SimSession::on_steer(double time_s, const control::Steer& s) {
  steered_ = true;
  overlay_.has_line_error = true;
  overlay_.line_seen = s.line_seen;
  overlay_.line_error = series_.plotted(s.error);
  line_error_ = s.error;
  series_.line_error(time_s, s.error);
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
  overlay_.state = mission_ ? control::MissionController::state_name(mission_->state()) : supervised_.name();
  overlay_.status = status_text(tick.time_s);
  const cv::Mat annotated = report::annotate_frame(raw, overlay_);
  // What the mission saw belongs to this frame only.
  overlay_.targets.clear();
  overlay_.aimed = -1;
  overlay_.line_mask.release();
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
  if (!steered_) {
    series_.no_line_error(t);
    overlay_.has_line_error = false;
  }
  if (tick.new_frame) show_frame(tick);
  for (report::Event& e : pending_) log(std::move(e));
  pending_.clear();
  log_ground_truth(tick);
  if (recorder_) recorder_->tick(tick_line(tick));
  steered_ = false;
}

std::string SimSession::tick_line(const sim::TickInfo& tick) const {
  std::string line = sim::tick_to_json_line(tick);
  line.pop_back();  // the closing brace: the session's fields follow
  if (mission_) line += std::string(",\"state\":\"") + control::MissionController::state_name(mission_->state()) + "\"";
  char extra[64];
  if (steered_) {
    std::snprintf(extra, sizeof extra, ",\"line_error\":%.17g", line_error_);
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
