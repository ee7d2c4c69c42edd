#include "vision/object_colour.h"

#include <algorithm>
#include <cmath>

#include "vision/colour_bands.h"
#include "vision/colour_lut.h"

namespace robocop::vision {

namespace {

// Chroma model: the class's sample hues widened by this [deg]: the spread of
// one paint's mean hue over lights, shading and noise…
constexpr double kSampleHueMargin_deg = 8.0;
// …and its mean's saturation at least this fraction of the least saturated
// sample's (a cylinder's shaded sides and a camera's white balance lower it).
constexpr double kSampleSaturationFrac = 0.5;
// An object's pixels lie within this of its class's pixel band [deg]: an
// orange's hues spread about ±15 deg about its mean, so its redder half
// falls in the red band and its yellower half within this of it.
constexpr double kNearMargin_deg = 25.0;
// At most this many pixels of a box are read (a grid over larger boxes):
// the mean of 256 noisy pixels moves by an eighth of a level (the read noise is 2).
constexpr long kMaxSamples = 256;
// An object with fewer unclipped pixels near its class than this fraction of
// its blob's (a sweet or a near cylinder clipped by the light) is not judged:
// what is left is its shaded rim, whose hue says little.
constexpr double kMinJudgedFrac = 0.25;

struct Near {  // a class's pixel band widened to take in its object's other pixels
  ColourClass cls;
  double hue_lo_deg, hue_hi_deg, saturation_min, min_value;
};

bool is_target(ColourClass c) { return c == ColourClass::Criminal || c == ColourClass::Hostage; }

double wrap_deg(double h) { return h - 360.0 * std::floor(h / 360.0); }

// Signed difference a - b in [-180, 180) [deg].
double hue_diff(double a, double b) { return wrap_deg(a - b + 180.0) - 180.0; }

// The narrowest hue interval holding all `hues` [deg] (they span well under
// a half turn): its start and its width.
std::pair<double, double> hue_span(const std::vector<double>& hues) {
  const double ref = hues.front();
  double lo = 0.0, hi = 0.0;
  for (const double h : hues) {
    const double d = hue_diff(h, ref);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {wrap_deg(ref + lo), hi - lo};
}

}  // namespace

std::vector<ObjectBand> object_bands(const ColourSet& set) {
  std::vector<ObjectBand> out;
  if (set.model == ModelKind::Chroma) {
    for (const ColourClass cls : {ColourClass::Criminal, ColourClass::Hostage}) {
      std::vector<double> hues;
      double min_sat = 1.0;
      for (const ColourSample& s : set.samples) {
        if (s.cls != cls) continue;
        double lin[3];
        for (std::size_t k = 0; k < 3; ++k) lin[k] = 255.0 * decode(set.samples_response(), s.bgr[k] / 255.0);
        const Hsv hsv = band_hsv(lin);
        hues.push_back(hsv.hue_deg);
        min_sat = std::min(min_sat, hsv.saturation);
      }
      if (hues.empty()) continue;
      const auto [start, width] = hue_span(hues);
      out.push_back({cls, wrap_deg(start - kSampleHueMargin_deg), wrap_deg(start + width + kSampleHueMargin_deg),
                     kSampleSaturationFrac * min_sat});
    }
  } else if (set.model == ModelKind::Bands) {
    // The pixel band itself: on seed 7's wide-paint frames (paints within
    // hue -15..15 and 90..160, saturation 0.5..1) the targets' object means
    // reached hue -18..+20 and 90..161 and saturation 0.35 (white balance,
    // JPEG and the highlights' blends), as far as the pixel bands' margins.
    for (const ColourBand& b : set.bands)
      if (is_target(b.cls)) out.push_back({b.cls, b.hue_lo_deg, b.hue_hi_deg, b.saturation_min});
  }
  return out;
}

ObjectColour::ObjectColour(const ColourSet& set, const std::array<float, 256>& linear)
    : bands_(object_bands(set)), linear_(linear), clip_level_(set.saturation) {
  std::vector<Near> near;
  for (const ObjectBand& b : bands_) {
    // The pixel band: the object band's own for chroma sets, the set's band for bands sets.
    double lo = b.hue_lo_deg, hi = b.hue_hi_deg, sat = b.saturation_min, min_value = set.min_value;
    for (const ColourBand& cb : set.bands)
      if (cb.cls == b.cls) {
        lo = cb.hue_lo_deg, hi = cb.hue_hi_deg, sat = cb.saturation_min, min_value = cb.min_value;
        break;
      }
    near.push_back({b.cls, wrap_deg(lo - kNearMargin_deg), wrap_deg(hi + kNearMargin_deg), sat, min_value});
  }
  if (near.empty()) return;
  std::array<float, 64> lin{}, perceptual{};  // of each cell's representative level
  for (std::size_t c = 0; c < 64; ++c) {
    lin[c] = linear[static_cast<std::size_t>(ColourLut::representative(static_cast<int>(c) << 2))];
    perceptual[c] = static_cast<float>(std::pow(std::max(lin[c], 0.0f) / 255.0, 1.0 / kBandsGamma));
  }
  near_cells_.assign(static_cast<std::size_t>(ColourLut::kCells), 0);
  for (std::size_t b = 0; b < 64; ++b)
    for (std::size_t g = 0; g < 64; ++g)
      for (std::size_t r = 0; r < 64; ++r) {
        const Hsv hsv = hsv_of_rgb(perceptual[r], perceptual[g], perceptual[b]);
        const float brightest = std::max({lin[b], lin[g], lin[r]});
        std::uint8_t bits = 0;
        for (const Near& n : near)
          if (brightest >= n.min_value && hsv.saturation >= n.saturation_min &&
              hue_in_band(hsv.hue_deg, n.hue_lo_deg, n.hue_hi_deg))
            bits |= class_bit(n.cls);
        near_cells_[static_cast<std::size_t>(ColourLut::index(static_cast<int>(b) << 2, static_cast<int>(g) << 2,
                                                               static_cast<int>(r) << 2))] = bits;
      }
}

std::array<double, 3> ObjectColour::mean(const cv::Mat& bgr, ColourClass cls, int x, int y, int w, int h,
                                         long* judged) const {
  if (judged) *judged = 0;
  if (near_cells_.empty()) return {0.0, 0.0, 0.0};
  const std::uint8_t bit = class_bit(cls);
  const long area = static_cast<long>(w) * h;
  const int step = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(area) / kMaxSamples))));
  double sum[3] = {0.0, 0.0, 0.0};
  long n = 0;
  for (int yy = y; yy < y + h; yy += step) {
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(yy);
    for (int xx = x; xx < x + w; xx += step) {
      const std::uint8_t* p = row + 3 * xx;
      if (std::max({p[0], p[1], p[2]}) >= clip_level_) continue;  // a clipped channel: its hue is wrong
      if (!(near_cells_[static_cast<std::size_t>(ColourLut::index(p[0], p[1], p[2]))] & bit)) continue;
      for (int k = 0; k < 3; ++k) sum[k] += linear_[p[k]];
      ++n;
    }
  }
  if (judged) *judged = n * step * step;
  if (n == 0) return {0.0, 0.0, 0.0};
  const double dn = static_cast<double>(n);
  return {sum[0] / dn, sum[1] / dn, sum[2] / dn};
}

bool ObjectColour::ok(const cv::Mat& bgr, ColourClass cls, int x, int y, int w, int h, long area) const {
  const auto band = std::find_if(bands_.begin(), bands_.end(), [cls](const ObjectBand& b) { return b.cls == cls; });
  if (band == bands_.end()) return true;
  long judged = 0;
  const std::array<double, 3> m = mean(bgr, cls, x, y, w, h, &judged);
  if (static_cast<double>(judged) < kMinJudgedFrac * static_cast<double>(area)) return true;
  const Hsv hsv = band_hsv(m.data());
  return hsv.saturation >= band->saturation_min && hue_in_band(hsv.hue_deg, band->hue_lo_deg, band->hue_hi_deg);
}

}  // namespace robocop::vision
