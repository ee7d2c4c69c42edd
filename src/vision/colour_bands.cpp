#include "vision/colour_bands.h"

#include <algorithm>
#include <cmath>

namespace robocop::vision {

namespace {

// Margins of the default bands beyond the paints' bands [deg, fraction].
constexpr double kHueMargin_deg = 5.0;
constexpr double kSaturationMargin = 0.15;
// The paints' bands (sim/paints.h's kWideReds and kWideGreens).
constexpr double kRedHalfWidth_deg = 15.0;
constexpr double kGreenLo_deg = 90.0, kGreenHi_deg = 160.0;
constexpr double kPaintSaturationMin = 0.5;
// The door frames' blue (rendered hue about 204°) and the line's white.
constexpr double kBlueLo_deg = 185.0, kBlueHi_deg = 255.0;
constexpr double kBlueSaturationMin = 0.35;
constexpr double kDoorMinValue = 24.0;        // [linear levels] the darkest the door follower was tuned with
constexpr double kLineSaturationMax = 0.15;   // white: nearly equal channels
constexpr double kLineMinValue = 120.0;       // [linear levels] brighter than the walls a line follower sees
constexpr double kTargetMinValue = 6.0;       // [linear levels] 3 σ of the simulated camera's read noise
// The least max − min of a criminal's (and a door's) linear levels: 3.5 σ of that noise
// (chosen on seed 7's frames, where 10 and 12 lost dark targets and lone
// floor specks are left to the segmenter's one-pixel filter and the shape test).
constexpr double kMinChroma = 7.0;
// A hostage is looked for deeper into the noise than a criminal: a hostage
// not seen is one the fire interlock cannot keep out of the line of fire,
// while a speck of noise taken for one only refuses a shot. A dark emerald
// paint (value 0.41) beside a criminal in a dim room reaches 2-4 linear
// levels of green after MJPEG's smoothing, under 6 and 7 (a hostage shot in
// run 82 of the seed-1 wide mission sweep); half those, 1.5 and 1.75 σ of
// the read noise, see it, and left seed 7's frames' precision as it was.
constexpr double kHostageMinValue = 3.0;   // [linear levels]
constexpr double kHostageMinChroma = 3.5;  // [linear levels]
constexpr int kClipLevel = 252;               // [raw levels] a channel here has lost its value

}  // namespace

std::vector<ColourBand> default_bands() {
  const double sat = kPaintSaturationMin - kSaturationMargin;
  return {
      {ColourClass::Criminal, 360.0 - kRedHalfWidth_deg - kHueMargin_deg, kRedHalfWidth_deg + kHueMargin_deg, sat, 1.0,
       kTargetMinValue, kMinChroma},
      {ColourClass::Hostage, kGreenLo_deg - kHueMargin_deg, kGreenHi_deg + kHueMargin_deg, sat, 1.0, kHostageMinValue,
       kHostageMinChroma},
      {ColourClass::Door, kBlueLo_deg, kBlueHi_deg, kBlueSaturationMin, 1.0, kDoorMinValue, kMinChroma},
      {ColourClass::Line, 0.0, 360.0, 0.0, kLineSaturationMax, kLineMinValue, kMinChroma},
  };
}

Hsv band_hsv(const double lin[3]) {
  auto p = [](double x) { return std::pow(std::max(x, 0.0) / 255.0, 1.0 / kBandsGamma); };
  return hsv_of_rgb(p(lin[2]), p(lin[1]), p(lin[0]));
}

std::uint8_t classify_bands(const ColourSet& set, const int raw[3], const double lin[3]) {
  int clipped = 0;
  for (int k = 0; k < 3; ++k) clipped += raw[k] >= kClipLevel;
  const double brightest = std::max({lin[0], lin[1], lin[2]});
  const double chroma = brightest - std::min({lin[0], lin[1], lin[2]});
  const Hsv hsv = band_hsv(lin);
  for (const ColourBand& band : set.bands) {
    if (brightest < band.min_value) continue;
    const bool neutral = band.saturation_min <= 0.0;
    if (clipped == 3) {
      if (neutral) return class_bit(band.cls);
      continue;
    }
    if (clipped == 2 && !neutral) continue;
    if (!neutral && chroma < band.min_chroma) continue;
    if (hsv.saturation < band.saturation_min || hsv.saturation > band.saturation_max) continue;
    if (!neutral && !hue_in_band(hsv.hue_deg, band.hue_lo_deg, band.hue_hi_deg)) continue;
    return class_bit(band.cls);
  }
  return 0;
}

}  // namespace robocop::vision
