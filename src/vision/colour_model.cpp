#include "vision/colour_model.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "vision/colour_bands.h"

namespace robocop::vision {

namespace {
constexpr ModelInfo kModels[] = {
    {ModelKind::Chroma, "chroma", "chromaticity bounds around calibrated samples, noise-aware (default)"},
    {ModelKind::Bands, "bands", "hue and saturation bands covering ordinary red and green paints, on linear light"},
    {ModelKind::Tutorial, "tutorial", "the tutorial's BGR box of +- 10 levels around each sample"},
};
}  // namespace

std::span<const ModelInfo> colour_models() { return kModels; }

const char* model_name(ModelKind m) {
  for (const ModelInfo& i : kModels)
    if (i.kind == m) return i.name;
  return "?";
}

std::optional<ModelKind> parse_model(const std::string& name) {
  for (const ModelInfo& i : kModels)
    if (name == i.name) return i.kind;
  return std::nullopt;
}

double default_tolerance(ModelKind m) { return m == ModelKind::Tutorial ? 10.0 : 0.07; }

ColourSet default_colours(ModelKind model) {
  ColourSet set;
  set.model = model;
  set.tolerance = default_tolerance(model);
  // The simulated arena's paints (sim/materials.h) at full light: criminal
  // albedo (0.08, 0.09, 0.72), hostage (0.12, 0.58, 0.14), door frame
  // (0.72, 0.38, 0.08), line 0.85 grey — times 255.
  // The line and the walls are both neutral grey; the line's higher min_value
  // keeps most of the dim walls out, and a line follower should look at the
  // floor rows of the image anyway.
  if (model == ModelKind::Bands) {
    set.bands = default_bands();
  } else if (model == ModelKind::Chroma) {
    set.samples = {
        {ColourClass::Criminal, {20.0, 23.0, 184.0}, std::nullopt, std::nullopt},
        {ColourClass::Hostage, {31.0, 148.0, 36.0}, std::nullopt, std::nullopt},
        {ColourClass::Line, {200.0, 200.0, 200.0}, 0.05, 120.0},
        // Door frames keep the darkest level (24) the door follower was tuned with.
        {ColourClass::Door, {184.0, 97.0, 20.0}, std::nullopt, 24.0},
    };
  } else {
    // The tutorial's way: the mean colour of each class where it was clicked in
    // a lit frame — here the mean of all target pixels in 100 frames of the lit
    // (ambient 1) arena at 640×480, measured with the renderer.
    set.samples = {
        {ColourClass::Criminal, {33.0, 37.0, 240.0}, std::nullopt, std::nullopt},
        {ColourClass::Hostage, {64.0, 229.0, 74.0}, std::nullopt, std::nullopt},
        {ColourClass::Line, {250.0, 250.0, 250.0}, std::nullopt, std::nullopt},
        {ColourClass::Door, {230.0, 150.0, 40.0}, std::nullopt, std::nullopt},
    };
  }
  return set;
}

namespace {

constexpr double kNoMatch = 2.0;  // a score above every match's (those are at most 1)

std::uint8_t classify_tutorial(const ColourSet& set, int b, int g, int r) {
  double best = kNoMatch;
  std::uint8_t bit = 0;
  for (const auto& s : set.samples) {
    const double tol = s.tolerance.value_or(set.tolerance);
    const double d = std::max({std::abs(b - s.bgr[0]), std::abs(g - s.bgr[1]), std::abs(r - s.bgr[2])});
    if (d > tol) continue;
    const double score = tol > 0.0 ? d / tol : 0.0;
    if (score < best) {
      best = score;
      bit = class_bit(s.cls);
    }
  }
  return bit;
}

// A sample whose chromaticity lies farther than this from grey is coloured.
constexpr double kNeutralChroma = 0.10;
// [of the noise widening] how much nearer a coloured sample than grey a pixel must be.
constexpr double kGreyMargin = 0.5;
// [of saturation − black_level] the least a clipped channel's implied value may be: a sample
// whose colour would leave that channel well below the clip level did not clip it.
constexpr double kClippedImpliedFrac = 0.9;

std::uint8_t classify_chroma(const ColourSet& set, const int v[3], const double lin[3]) {
  // (raw levels v for clipping, linear levels lin for colour)
  const double brightest = std::max({lin[0], lin[1], lin[2]});
  if (brightest < set.min_value) return 0;
  int clipped = 0, clipped_channel = -1;
  for (int k = 0; k < 3; ++k)
    if (v[k] >= set.saturation) {
      ++clipped;
      clipped_channel = k;
    }
  if (clipped == 2) return 0;  // one exact channel says nothing about the colour
  const double bl = set.black_level;
  const double x[3] = {std::max(lin[0] - bl, 0.0), std::max(lin[1] - bl, 0.0), std::max(lin[2] - bl, 0.0)};
  // Sum over the channels that carry exact values.
  double sum = 0.0;
  for (int k = 0; k < 3; ++k)
    if (clipped != 1 || k != clipped_channel) sum += x[k];
  if (sum <= 0.0 && clipped != 3) return 0;
  double best = kNoMatch;
  std::uint8_t bit = 0;
  for (const auto& s : set.samples) {
    const double y[3] = {std::max(s.bgr[0] - bl, 0.0), std::max(s.bgr[1] - bl, 0.0),
                         std::max(s.bgr[2] - bl, 0.0)};
    const double sy_all = y[0] + y[1] + y[2];
    if (sy_all <= 0.0) continue;
    if (s.min_value && brightest < *s.min_value) continue;
    const double tol = s.tolerance.value_or(set.tolerance);
    double d = 0.0, allow = tol;
    if (clipped == 3) {
      // Every channel clipped: only a near-neutral (white) sample can match.
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(y[k] / sy_all - 1.0 / 3.0));
    } else if (clipped == 1) {
      // One channel clipped: the other two keep their exact ratio, and the
      // clipped one must be bright enough that the sample's colour would clip it.
      double sy = 0.0;
      for (int k = 0; k < 3; ++k)
        if (k != clipped_channel) sy += y[k];
      if (sy <= 0.0) continue;
      for (int k = 0; k < 3; ++k)
        if (k != clipped_channel) d = std::max(d, std::abs(x[k] / sum - y[k] / sy));
      allow = tol + set.noise_margin / sum;
      const double implied = sum * y[clipped_channel] / sy;  // the clipped channel's true value
      if (implied < kClippedImpliedFrac * (set.saturation - bl)) continue;
    } else {
      double sample_to_grey = 0.0, pixel_to_grey = 0.0;
      for (int k = 0; k < 3; ++k) {
        d = std::max(d, std::abs(x[k] / sum - y[k] / sy_all));
        sample_to_grey = std::max(sample_to_grey, std::abs(y[k] / sy_all - 1.0 / 3.0));
        pixel_to_grey = std::max(pixel_to_grey, std::abs(x[k] / sum - 1.0 / 3.0));
      }
      allow = tol + set.noise_margin / sum;
      // A coloured sample never claims a pixel that is not nearer to it than
      // to grey by half the noise widening: the widened bounds of a dark pixel
      // would otherwise reach the noisy grey of a dim floor or wall.
      if (sample_to_grey > kNeutralChroma && d + kGreyMargin * set.noise_margin / sum >= pixel_to_grey) continue;
    }
    if (d > allow) continue;
    const double score = allow > 0.0 ? d / allow : 0.0;
    if (score < best) {
      best = score;
      bit = class_bit(s.cls);
    }
  }
  return bit;
}

}  // namespace

double linear_level(const Response& response, double level) {
  return response.linear() ? level : 255.0 * decode(response, level / 255.0);
}

ColourSet linearised(const ColourSet& set, const Response& response) {
  ColourSet out = set;
  const Response from = set.samples_response();
  if (set.model == ModelKind::Tutorial) {  // the tutorial's box is on the camera's raw levels
    if (from.srgb == response.srgb && from.gamma == response.gamma) return out;
    for (ColourSample& s : out.samples)
      for (double& c : s.bgr) c = 255.0 * encode(response, linear_level(from, c) / 255.0);
    return out;
  }
  for (ColourSample& s : out.samples)
    for (double& c : s.bgr) c = linear_level(from, c);
  out.black_level = linear_level(from, set.black_level);
  out.samples_srgb = false;
  out.samples_gamma = 1.0;
  return out;
}

std::uint8_t classify_linearised(const ColourSet& linear_set, const Response& response, int b, int g, int r) {
  if (linear_set.model == ModelKind::Tutorial) return classify_tutorial(linear_set, b, g, r);
  const int raw[3] = {b, g, r};
  const double lin[3] = {linear_level(response, b), linear_level(response, g), linear_level(response, r)};
  return linear_set.model == ModelKind::Chroma ? classify_chroma(linear_set, raw, lin)
                                               : classify_bands(linear_set, raw, lin);
}

std::uint8_t classify_reference(const ColourSet& set, int b, int g, int r, const Response& response) {
  return classify_linearised(linearised(set, response), response, b, g, r);
}


namespace {

template <class Bad>
void validate_bands(const ColourSet& set, const Bad& bad) {
  if (set.bands.empty()) bad("no colour bands (expected at least one under 'bands')");
  for (std::size_t i = 0; i < set.bands.size(); ++i) {
    const ColourBand& b = set.bands[i];
    const std::string where = "bands[" + std::to_string(i) + "]";
    auto in = [&](double v, double lo, double hi, const char* key) {
      if (!std::isfinite(v) || v < lo || v > hi)
        bad(where + "." + key + " = " + std::to_string(v) + " is out of range (expected " + std::to_string(lo) +
            ".." + std::to_string(hi) + ")");
    };
    in(b.hue_lo_deg, 0.0, 360.0, "hue_lo_deg");
    in(b.hue_hi_deg, 0.0, 360.0, "hue_hi_deg");
    in(b.saturation_min, 0.0, 1.0, "saturation_min");
    in(b.saturation_max, b.saturation_min, 1.0, "saturation_max");
    in(b.min_value, 0.0, 255.0, "min_value");
  }
}

}  // namespace

void validate_colours(const ColourSet& set, const std::string& what) {
  auto bad = [&](const std::string& msg) { throw InputError(what + ": " + msg); };
  auto finite = [](double v) { return std::isfinite(v); };
  if (set.model == ModelKind::Bands) {
    validate_bands(set, bad);
  } else if (set.samples.empty()) {
    bad("no colour samples (expected at least one under 'samples')");
  }
  const double max_tol = set.model == ModelKind::Tutorial ? 255.0 : 1.0;
  auto check_tol = [&](double t, const std::string& where) {
    if (!finite(t) || t < 0.0 || t > max_tol)
      bad(where + " = " + std::to_string(t) + " is out of range (expected 0.." +
          (set.model == ModelKind::Chroma ? std::string("1 for the chroma model")
                                          : std::string("255 for the tutorial model")) + ")");
  };
  check_tol(set.tolerance, "tolerance");
  if (!finite(set.noise_margin) || set.noise_margin < 0.0 || set.noise_margin > 255.0)
    bad("noise_margin = " + std::to_string(set.noise_margin) + " is out of range (expected 0..255)");
  if (!finite(set.min_value) || set.min_value < 0.0 || set.min_value > 255.0)
    bad("min_value = " + std::to_string(set.min_value) + " is out of range (expected 0..255)");
  if (!finite(set.saturation) || set.saturation < 1.0 || set.saturation > 255.0)
    bad("saturation = " + std::to_string(set.saturation) + " is out of range (expected 1..255)");
  if (!finite(set.black_level) || set.black_level < 0.0 || set.black_level > 254.0)
    bad("black_level = " + std::to_string(set.black_level) + " is out of range (expected 0..254)");
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const auto& s = set.samples[i];
    const std::string where = "samples[" + std::to_string(i) + "]";
    for (int k = 0; k < 3; ++k)
      if (!finite(s.bgr[k]) || s.bgr[k] < 0.0 || s.bgr[k] > 255.0)
        bad(where + ".bgr[" + std::to_string(k) + "] = " + std::to_string(s.bgr[k]) +
            " is out of range (expected 0..255)");
    if (s.tolerance) check_tol(*s.tolerance, where + ".tolerance");
    if (s.min_value && (!finite(*s.min_value) || *s.min_value < 0.0 || *s.min_value > 255.0))
      bad(where + ".min_value = " + std::to_string(*s.min_value) + " is out of range (expected 0..255)");
  }
}

}  // namespace robocop::vision
