// The arena's paints as a colour picker shows them, and the bands the
// generator draws varied paints from.
//
// A paint is stored as its linear reflectance B, G, R (what the renderer
// multiplies light by); its look is the sRGB encoding of that reflectance
// under white light, as hex and HSV. The wide bands are the paints a team
// may meet: ordinary red paints from crimson to vermilion, greens from
// yellowish to bluish (olive to emerald).
#pragma once

#include <array>
#include <string>

#include "common/colour_space.h"
#include "common/rng.h"

namespace robocop::sim {

struct PaintLook {
  std::string hex;  // "#rrggbb"
  double hue_deg = 0.0, saturation = 0.0, value = 0.0;
};

PaintLook paint_look(const std::array<double, 3>& albedo_bgr);

// The linear reflectance B, G, R of the paint that looks `hsv` in sRGB.
std::array<double, 3> paint_of_hsv(const Hsv& hsv);

// A band of paints in sRGB HSV: hue in [hue_lo, hue_hi] degrees (may wrap
// below 0), saturation and value in their intervals.
struct PaintBand {
  double hue_lo_deg, hue_hi_deg, saturation_lo, saturation_hi, value_lo, value_hi;
};
inline constexpr PaintBand kWideReds{-15.0, 15.0, 0.5, 1.0, 0.4, 1.0};
inline constexpr PaintBand kWideGreens{90.0, 160.0, 0.5, 1.0, 0.4, 1.0};

// A paint drawn uniformly from the band (hue, then saturation, then value).
std::array<double, 3> draw_paint(const PaintBand& band, Rng& rng);

}  // namespace robocop::sim
