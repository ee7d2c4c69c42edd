#include "apps/vision_eval_look.h"

#include "common/rng.h"
#include "sim/paints.h"

namespace robocop::cli {

namespace {
// The mission turns in place at up to about 3 rad/s; motion blur is judged there.
constexpr double kBlurYawRate_radps = 3.0;
constexpr double kBlurShutter_s = 1.0 / 30.0;  // the longest exposure at 30 frames a second
constexpr std::uint64_t kLookStream = 0x100cull;
}  // namespace

double FrameLook::yaw_rate_radps() const { return blur ? kBlurYawRate_radps : 0.0; }

void add_look_options(CLI::App& cmd, FrameLook& look) {
  cmd.add_option("--paints", look.paints,
                 "classic (the built-in red and green) or wide (each arena's paints drawn from red hue -15..15 deg, "
                 "green 90..160 deg, saturation 0.5..1, value 0.4..1)")
      ->check(CLI::IsMember({"classic", "wide"}))
      ->capture_default_str();
  cmd.add_option("--camera", look.camera,
                 "The camera's response: srgb (every webcam), linear (the old renderer's frames), auto-exposure "
                 "(sRGB with auto exposure and white balance, lagging)")
      ->check(CLI::IsMember({"srgb", "linear", "auto-exposure"}))
      ->capture_default_str();
  cmd.add_option("--specular", look.specular, "Fraction of the cylinders that are glossy plastic (0..1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd.add_option("--jpeg", look.jpeg, "MJPEG quality of the frames, 1..100 (0: raw)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd.add_flag("--blur", look.blur, "Motion blur: each frame taken turning at up to 3 rad/s with a 1/30 s shutter");
}

void apply_look(const FrameLook& look, sim::Arena& arena, std::uint64_t seed) {
  Rng rng(seed ^ kLookStream);
  if (look.paints == "wide") {
    arena.paints.criminal = sim::draw_paint(sim::kWideReds, rng);
    arena.paints.hostage = sim::draw_paint(sim::kWideGreens, rng);
  }
  for (sim::Room& room : arena.rooms)
    for (sim::Target& t : room.targets) t.glossy = rng.uniform() < look.specular;
  robot::CameraParams& cam = arena.robot.camera;
  cam.srgb = look.camera != "linear";
  cam.gamma = 1.0;
  cam.auto_exposure = cam.auto_white_balance = look.camera == "auto-exposure";
  cam.jpeg_quality = look.jpeg;
  cam.exposure_time_s = look.blur ? kBlurShutter_s : 0.0;
}

}  // namespace robocop::cli
