// The bands colour model (colour_bands.h) and the camera's response undone
// before classifying (colour_model.h): the paints a team meets are classified
// out of the box at any brightness, the colours that are not theirs are not.
#include <gtest/gtest.h>

#include <cmath>

#include "common/colour_space.h"
#include "common/errors.h"
#include "common/rng.h"
#include "vision/colour_bands.h"
#include "vision/colour_lut.h"
#include "vision/colour_model.h"
#include "vision/colours_file.h"

namespace robocop::vision {
namespace {

constexpr Response kSrgb{true, 1.0};

// The raw sRGB pixel of a paint seen in HSV (sRGB) under light `light` (a
// fraction of full scale, linear), noise-free.
std::array<int, 3> pixel_of(const Hsv& paint, double light) {
  const auto rgb = rgb_of_hsv(paint);
  std::array<int, 3> bgr{};
  for (int k = 0; k < 3; ++k)
    bgr[static_cast<size_t>(2 - k)] =
        static_cast<int>(std::lround(255.0 * srgb_encode(srgb_decode(rgb[static_cast<size_t>(k)]) * light)));
  return bgr;
}

std::uint8_t classify(const ColourSet& set, const std::array<int, 3>& p) {
  return classify_reference(set, p[0], p[1], p[2], kSrgb);
}

// Paints drawn over the wide bands (red hue -15..15, green 90..160, saturation
// and value 0.5..1), lit from full light down to a tenth: every one is its class.
TEST(ColourBands, EveryPaintOfTheWideBandsIsItsClassAtAnyLight) {
  const ColourSet set = default_colours(ModelKind::Bands);
  Rng rng(11);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const bool red = i % 2 == 0;
    const Hsv paint{red ? rng.uniform(-15.0, 15.0) : rng.uniform(90.0, 160.0), rng.uniform(0.5, 1.0),
                    rng.uniform(0.4, 1.0)};
    const double light = rng.uniform(0.1, 1.0);
    const auto p = pixel_of(paint, light);
    if (srgb_decode(paint.value) * light * 255.0 < 12.0) continue;  // too dark to carry colour (min_chroma)
    ++checked;
    EXPECT_EQ(classify(set, p), class_bit(red ? ColourClass::Criminal : ColourClass::Hostage))
        << "hue " << paint.hue_deg << " sat " << paint.saturation << " value " << paint.value << " light " << light;
  }
  EXPECT_GT(checked, 1500);
}

// Colours that are not the targets': orange, pink, yellow-green, and grey.
TEST(ColourBands, OrangePinkYellowGreenAndGreyAreNoTarget) {
  const ColourSet set = default_colours(ModelKind::Bands);
  const std::uint8_t targets = class_bit(ColourClass::Criminal) | class_bit(ColourClass::Hostage);
  for (const Hsv& c : {Hsv{30.0, 1.0, 1.0}, Hsv{35.0, 0.8, 0.6},   // orange, dark orange (brown)
                       Hsv{350.0, 0.25, 1.0}, Hsv{0.0, 0.3, 0.9},  // pinks
                       Hsv{70.0, 0.8, 0.8}, Hsv{80.0, 0.7, 0.6},   // yellow-greens
                       Hsv{0.0, 0.0, 0.5}})                        // grey
    for (double light : {1.0, 0.5, 0.2})
      EXPECT_EQ(classify(set, pixel_of(c, light)) & targets, 0)
          << "hue " << c.hue_deg << " sat " << c.saturation << " light " << light;
}

// The response undone: a chroma sample clicked on an sRGB image classifies the
// sRGB pixel as its linear twin on a linear camera.
TEST(ColourModel, TheResponseIsUndoneBeforeClassifying) {
  const ColourSet set = default_colours(ModelKind::Chroma);
  const std::array<double, 3> lin{20.0, 23.0, 184.0};  // the criminal sample, linear
  ColourSet srgb_set = set;
  srgb_set.samples_srgb = true;  // clicked on an sRGB image
  for (ColourSample& s : srgb_set.samples)
    for (double& c : s.bgr) c = 255.0 * srgb_encode(c / 255.0);
  const auto enc = [](double v) { return static_cast<int>(std::lround(255.0 * srgb_encode(v / 255.0))); };
  EXPECT_EQ(classify_reference(srgb_set, enc(lin[0]), enc(lin[1]), enc(lin[2]), kSrgb),
            class_bit(ColourClass::Criminal));
  // The built-in samples are linear levels: the same on an sRGB camera.
  EXPECT_EQ(classify_reference(set, enc(lin[0]), enc(lin[1]), enc(lin[2]), kSrgb), class_bit(ColourClass::Criminal));
  // Read as linear, the encoded pixel is far too pale for the sample.
  EXPECT_EQ(classify_reference(set, enc(lin[0]), enc(lin[1]), enc(lin[2])), 0);
}

TEST(ColourLut, EqualsTheReferenceThroughTheResponse) {
  const ColourSet set = default_colours(ModelKind::Bands);
  const ColourLut lut(set, kSrgb);
  Rng rng(5);
  for (int i = 0; i < 20000; ++i) {
    const int b = rng.uniform_int(0, 255), g = rng.uniform_int(0, 255), r = rng.uniform_int(0, 255);
    const auto rep = [](int v) { return ColourLut::representative(v); };
    ASSERT_EQ(lut.lookup(b, g, r), classify_reference(set, rep(b), rep(g), rep(r), kSrgb)) << b << "," << g << "," << r;
  }
}

TEST(ColoursFile, BandsRoundTrip) {
  const ColourSet set = default_colours(ModelKind::Bands);
  const ColourSet back = parse_colours_yaml(colours_to_yaml(set), "bands.yaml");
  ASSERT_EQ(back.model, ModelKind::Bands);
  ASSERT_EQ(back.bands.size(), set.bands.size());
  for (size_t i = 0; i < set.bands.size(); ++i) {
    EXPECT_EQ(back.bands[i].cls, set.bands[i].cls);
    EXPECT_DOUBLE_EQ(back.bands[i].hue_lo_deg, set.bands[i].hue_lo_deg);
    EXPECT_DOUBLE_EQ(back.bands[i].saturation_min, set.bands[i].saturation_min);
    EXPECT_DOUBLE_EQ(back.bands[i].min_value, set.bands[i].min_value);
  }
  EXPECT_THROW(parse_colours_yaml("model: bands\nbands: []\n", "empty.yaml"), InputError);
  EXPECT_THROW(parse_colours_yaml("model: bands\nbands:\n  - class: criminal\n    hue_lo_deg: 400\n", "bad.yaml"),
               InputError);
}

}  // namespace
}  // namespace robocop::vision
