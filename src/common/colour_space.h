// Colour spaces shared by the renderer (what a camera encodes), vision (what
// it undoes before classifying) and the arena's paints (what a colour picker
// shows).
//
// Transfer functions map a linear value in [0, 1] (light, reflectance) to an
// encoded one in [0, 1] and back: IEC 61966-2-1 sRGB (a linear toe below
// 0.0031308, then 1.055·x^(1/2.4) − 0.055: about a gamma of 2.2), or a pure
// power law x^(1/gamma) (gamma 1: a linear sensor). Both are exact inverses
// of their decoders up to rounding.
//
// HSV here is computed from encoded R, G, B in [0, 1] as image editors do:
// hue in degrees [0, 360), saturation 1 − min/max, value max. Under a pure
// power-law encoding, scaling the light scales every channel by the same
// factor, so hue and saturation do not change with brightness.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace robocop {

struct Response {
  bool srgb = true;    // the sRGB curve; false: the power law below
  double gamma = 1.0;  // with srgb false: encoded = linear^(1/gamma); 1 is a linear sensor
  bool linear() const { return !srgb && gamma == 1.0; }
};

inline double srgb_encode(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}

inline double srgb_decode(double v) {
  v = std::clamp(v, 0.0, 1.0);
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

inline double encode(const Response& r, double linear) {
  if (r.srgb) return srgb_encode(linear);
  return std::pow(std::clamp(linear, 0.0, 1.0), 1.0 / r.gamma);
}

inline double decode(const Response& r, double encoded) {
  if (r.srgb) return srgb_decode(encoded);
  return std::pow(std::clamp(encoded, 0.0, 1.0), r.gamma);
}

struct Hsv {
  double hue_deg = 0.0;     // [0, 360)
  double saturation = 0.0;  // [0, 1]
  double value = 0.0;       // [0, 1]
};

inline Hsv hsv_of_rgb(double r, double g, double b) {
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b}), c = mx - mn;
  Hsv out;
  out.value = mx;
  out.saturation = mx > 0.0 ? c / mx : 0.0;
  if (c <= 0.0) return out;
  double h;
  if (mx == r) h = (g - b) / c;
  else if (mx == g) h = 2.0 + (b - r) / c;
  else h = 4.0 + (r - g) / c;
  h *= 60.0;
  out.hue_deg = h < 0.0 ? h + 360.0 : h;
  return out;
}

// R, G, B in [0, 1] of an HSV colour (hue any number of degrees).
inline std::array<double, 3> rgb_of_hsv(const Hsv& c) {
  const double h = std::fmod(std::fmod(c.hue_deg, 360.0) + 360.0, 360.0) / 60.0;
  const double chroma = c.value * c.saturation;
  const double x = chroma * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0));
  const double m = c.value - chroma;
  std::array<double, 3> rgb{};
  switch (static_cast<int>(h)) {
    case 0: rgb = {chroma, x, 0.0}; break;
    case 1: rgb = {x, chroma, 0.0}; break;
    case 2: rgb = {0.0, chroma, x}; break;
    case 3: rgb = {0.0, x, chroma}; break;
    case 4: rgb = {x, 0.0, chroma}; break;
    default: rgb = {chroma, 0.0, x}; break;
  }
  for (double& v : rgb) v += m;
  return rgb;
}

}  // namespace robocop
