#include "apps/mission_watch.h"

namespace robocop::cli {

namespace {

constexpr double kGaugeFullScale_m = 0.03;    // two sensor spacings: the sensors follower's "lost" error
constexpr double kGaugeFullScaleOther = 1.0;  // half-widths (tutorial), radians (door)

std::string track_text(int track) { return track >= 0 ? "track " + std::to_string(track) : std::string("?"); }

}  // namespace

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

MissionWatch::MissionWatch(control::MissionController* mission, report::RunSeries& series, double time_s)
    : mission_(mission), series_(series) {
  const bool metres = series_.plotted_unit() == "mm";
  overlay_.line_full_scale = metres ? series_.plotted(kGaugeFullScale_m) : kGaugeFullScaleOther;
  overlay_.line_error_unit = series_.plotted_unit();
  if (!mission_) return;
  mission_->set_observer(this);
  const char* state = control::MissionController::state_name(mission_->state());
  events_.push_back(mission_event({control::MissionEventKind::State, time_s, state, -1, {}}));
}

MissionWatch::~MissionWatch() {
  if (mission_) mission_->set_observer(nullptr);
}

std::vector<report::Event> MissionWatch::take_events() {
  std::vector<report::Event> out;
  out.swap(events_);
  return out;
}

report::FrameOverlay MissionWatch::frame_overlay(const std::string& state, const std::string& status) {
  report::FrameOverlay o = overlay_;
  o.state = state;
  o.status = status;
  overlay_.targets.clear();
  overlay_.aimed = -1;
  overlay_.line_mask = cv::Mat();  // the next frame's mask gets a buffer of its own: `o` keeps this one
  return o;
}

void MissionWatch::end_tick(double time_s) {
  if (!steered_) {
    series_.no_line_error(time_s);
    overlay_.has_line_error = false;
  }
  steered_ = false;
}

void MissionWatch::on_event(const control::MissionEvent& e) { events_.push_back(mission_event(e)); }

void MissionWatch::on_frame(const control::MissionFrame& f) {
  overlay_.targets.assign(f.targets.begin(), f.targets.end());
  overlay_.aimed = f.aimed ? static_cast<int>(f.aimed - f.targets.data()) : -1;
  if (f.line_mask) f.line_mask->copyTo(overlay_.line_mask);
  int criminals = 0, hostages = 0;
  for (const vision::Target& t : f.targets) (t.kind == vision::ColourClass::Criminal ? criminals : hostages)++;
  series_.detections(f.time_s, criminals, hostages);
}

void MissionWatch::on_steer(double time_s, const control::Steer& s) {
  steered_ = true;
  line_error_ = s.error;
  overlay_.has_line_error = true;
  overlay_.line_seen = s.line_seen;
  overlay_.line_error = series_.plotted(s.error);
  series_.line_error(time_s, s.error);
}

}  // namespace robocop::cli
