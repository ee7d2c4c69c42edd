#include "sim/paints.h"

#include <cmath>
#include <cstdio>

namespace robocop::sim {

PaintLook paint_look(const std::array<double, 3>& albedo_bgr) {
  const double r = srgb_encode(albedo_bgr[2]), g = srgb_encode(albedo_bgr[1]), b = srgb_encode(albedo_bgr[0]);
  const Hsv hsv = hsv_of_rgb(r, g, b);
  auto byte = [](double v) { return static_cast<int>(std::lround(v * 255.0)); };
  char hex[8];
  std::snprintf(hex, sizeof hex, "#%02x%02x%02x", byte(r) & 0xff, byte(g) & 0xff, byte(b) & 0xff);
  return {hex, hsv.hue_deg, hsv.saturation, hsv.value};
}

std::array<double, 3> paint_of_hsv(const Hsv& hsv) {
  const auto rgb = rgb_of_hsv(hsv);
  return {srgb_decode(rgb[2]), srgb_decode(rgb[1]), srgb_decode(rgb[0])};
}

std::array<double, 3> draw_paint(const PaintBand& band, Rng& rng) {
  Hsv hsv;
  hsv.hue_deg = rng.uniform(band.hue_lo_deg, band.hue_hi_deg);
  hsv.saturation = rng.uniform(band.saturation_lo, band.saturation_hi);
  hsv.value = rng.uniform(band.value_lo, band.value_hi);
  return paint_of_hsv(hsv);
}

}  // namespace robocop::sim
