#include "sim/arena_variety.h"

#include "common/rng.h"
#include "sim/paints.h"

namespace robocop::sim {

namespace {
// Keeps the variety's draws apart from the layout's (same seed, other stream).
constexpr std::uint64_t kVarietyStream = 0x7a51e7b0c01001ull;
constexpr double kGlossyChance = 0.5;
constexpr double kMaxFloorSheen = 0.4;      // a waxed floor's highlight, of a white albedo
constexpr int kMinJpegQuality = 60;         // webcams' MJPEG streams span about 60..95
constexpr int kMaxJpegQuality = 95;
constexpr double kAutoExposureChance = 0.5;
constexpr double kAutoWhiteBalanceChance = 1.0 / 3.0;
constexpr double kMaxShutter_s = 1.0 / 30.0;  // the longest exposure at 30 frames a second
}  // namespace

const char* variety_name(Variety v) { return v == Variety::Wide ? "wide" : "classic"; }

std::optional<Variety> parse_variety(const std::string& name) {
  if (name == "classic") return Variety::Classic;
  if (name == "wide") return Variety::Wide;
  return std::nullopt;
}

void apply_variety(Arena& arena, Variety variety, std::uint64_t seed) {
  if (variety == Variety::Classic) return;
  Rng rng(seed ^ kVarietyStream);
  arena.paints.criminal = draw_paint(kWideReds, rng);
  arena.paints.hostage = draw_paint(kWideGreens, rng);
  for (Room& room : arena.rooms)
    for (Target& t : room.targets) t.glossy = rng.chance(kGlossyChance);
  arena.lighting.floor_sheen = rng.uniform(0.0, kMaxFloorSheen);
  robot::CameraParams& cam = arena.robot.camera;
  cam.srgb = true;  // as every webcam
  cam.jpeg_quality = rng.uniform_int(kMinJpegQuality, kMaxJpegQuality);
  cam.auto_exposure = rng.chance(kAutoExposureChance);
  cam.auto_white_balance = rng.chance(kAutoWhiteBalanceChance);
  cam.exposure_time_s = rng.uniform(0.0, kMaxShutter_s);
}

}  // namespace robocop::sim
