// The bands colour model (colour_model.h's ModelKind::Bands): which band of
// hue and saturation a pixel's light falls in.
//
// A pixel is classified from its linear levels x (the camera's response
// undone): it carries colour when its brightest channel reaches the band's
// min_value and max(x) − min(x) reaches the set's min_chroma; its hue and
// saturation are those of x^(1/2.2), so scaling the light leaves them as
// they are, and they read as an image editor shows the paint. Two channels
// clipped leave no colour (class 0); three clipped is white, for a neutral
// band only. Bands never overlap in the defaults; if they do, the first
// listed wins.
//
// The default bands and why: the paints a team meets (sim/paints.h's wide
// bands: red hue −15..15°, green 90..160°, saturation and value 0.5..1) with
// a margin for sensor noise and JPEG's chroma error (5° of hue, 0.15 of
// saturation); orange (hue above 20°), brown as dark orange, pink (saturation
// below 0.35) and yellow-green (hue ≤ 85°) fall outside. A red-brown is, by
// hue, a dark red and is not told apart (docs/vision.md, Known gaps). The door
// frames' blue and the white line keep bands of their own.
#pragma once

#include <cstdint>
#include <vector>

#include "vision/colour_model.h"

namespace robocop::vision {

// The power that re-encodes linear light for hue and saturation: a display's
// gamma, so that bands read as the paint's HSV in an image editor.
inline constexpr double kBandsGamma = 2.2;

std::vector<ColourBand> default_bands();

// Whether `hue` lies in [lo, hi] [deg]; lo > hi wraps through 0.
inline bool hue_in_band(double hue, double lo, double hi) {
  return lo <= hi ? hue >= lo && hue <= hi : hue >= lo || hue <= hi;
}

// The class bit of the first band (raw levels for clipping, linear levels for colour).
std::uint8_t classify_bands(const ColourSet& set, const int raw[3], const double lin[3]);

// Hue, saturation and value of linear levels B, G, R, as the bands see them.
Hsv band_hsv(const double lin[3]);

}  // namespace robocop::vision
