// The simulated robot driven over a pty, its camera over HTTP, see world_on_pty.h.
#include "fil/world_on_pty.h"

#include <opencv2/imgcodecs.hpp>

namespace robocop::fil {

namespace {

// The simulation's own controller: commands come over the pty instead.
class PassiveController final : public robot::Controller {
public:
  robot::Command step(const robot::Observation&) override { return {}; }
  std::string name() const override { return "host on the pty"; }
};

// sim::Actuation over a PacedFirmware: the pins drive the body; commands are
// the outside host's, so command() has nothing to do. The simulation's time
// t is the firmware's t0 + t (the firmware ran while waiting for a client).
class PtyActuation final : public sim::Actuation {
public:
  PtyActuation(PacedFirmware& firmware, double t0_s) : firmware_(firmware), t0_s_(t0_s) {}

  void command(const robot::Command&, double) override {}
  sim::ActuatorOutputs advance(double t_s, const LineSensorReadings& analog) override {
    firmware_.set_line_sensors(analog);
    firmware_.run_to(t0_s_ + t_s);
    sensors_ = analog;
    return {firmware_.left_duty(), firmware_.right_duty(), firmware_.take_shots() > 0};
  }
  LineSensorReadings reported_sensors() const override { return sensors_; }
  std::string name() const override { return "firmware on " + firmware_.pty_path(); }

private:
  PacedFirmware& firmware_;
  double t0_s_;
  LineSensorReadings sensors_{};
};

}  // namespace

WorldOnPty::WorldOnPty(const sim::Arena& arena, const std::string& elf_path, WorldOnPtyOptions options)
    : options_(options), firmware_(elf_path), server_(options.camera_port), simulation_(arena, sim_options(arena)) {}

WorldOnPty::~WorldOnPty() = default;

sim::SimOptions WorldOnPty::sim_options(const sim::Arena& arena) const {
  sim::SimOptions o;
  o.seed = options_.noise_seed ? options_.noise_seed : arena.seed + 1;
  o.render = true;
  return o;
}

bool WorldOnPty::run(const std::function<bool()>& stop) {
  // The pty is served from the start, so a host may open it before the camera.
  while (server_.clients_served() == 0) {
    if (stop && stop()) {
      end_reason_ = "stopped before a camera client came";
      return false;
    }
    firmware_.run_to(firmware_.now_s() + options_.client_poll_s);
  }
  const double t0 = firmware_.now_s();
  PassiveController passive;
  PtyActuation actuation(firmware_, t0);
  sim::TickInfo info;
  std::vector<std::uint8_t> jpeg;
  const std::vector<int> params{cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality};
  end_reason_.clear();
  while (simulation_.tick(passive, actuation, info)) {
    lags_s_.push_back(firmware_.lag_s());
    if (info.new_frame) {
      cv::imencode(".jpg", simulation_.last_frame(), jpeg, params);
      server_.publish(jpeg);
    }
    if (stop && stop()) {
      end_reason_ = "stopped (signal)";
      break;
    }
    if (options_.seconds > 0.0 && simulation_.time_s() >= options_.seconds) {
      end_reason_ = "--seconds reached";
      break;
    }
  }
  return true;
}

sim::RunResult WorldOnPty::result() const {
  sim::RunResult r = simulation_.result();
  if (!end_reason_.empty()) r.end_reason = end_reason_;
  return r;
}

}  // namespace robocop::fil
