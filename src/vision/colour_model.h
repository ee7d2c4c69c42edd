// Colour models: which class, if any, a BGR pixel belongs to.
//
// A ColourSet is what calibration produces and a colours file stores: the
// model kind, its tolerances and the calibrated samples (a BGR value per class,
// several allowed). classify_reference() is the exact, slow definition of the
// model; ColourLut (colour_lut.h) compiles it into a table for the hot path.
//
// Three models:
//  * Bands (default) — ColourBand below: hue and saturation bands that cover
//    the paints a team may meet out of the box (reds crimson to vermilion,
//    greens olive-yellowish to bluish), on linear light.
//  * Tutorial — the tutorial's box: a pixel matches a sample when each of B, G,
//    R is within ±tolerance (default 10) of the sample's value.
//  * Chroma — darkness-robust: with S = B+G+R (after subtracting black_level),
//    the chromaticity (B,G,R)/S must lie within an L∞ distance of
//    tolerance + noise_margin/S of the sample's chromaticity, and the brightest
//    channel must reach min_value. Dimming the light scales B, G and R together,
//    which leaves chromaticity unchanged; sensor noise of a fixed number of
//    levels moves chromaticity by about noise/S, which the noise_margin/S term
//    absorbs, so bounds widen exactly as fast as darkness makes colours
//    uncertain, and pixels too dark to carry colour are left unclassified.
//    Widened that far, a coloured sample's bounds would reach the noisy grey
//    of a dim floor, so a coloured sample (farther than 0.10 from grey) claims
//    a pixel only when its chromaticity is nearer to the sample than to grey
//    by at least half the widening (noise_margin/(2S)).
// Clipping: a channel at `saturation` (252 and above) has lost its true value, which
// breaks chromaticity exactly where the headlight is brightest. With one
// channel clipped the other two keep their exact ratio, which must match the
// sample's, and the sample's colour must imply a clipped value (≥ 90 % of
// saturation) there; with two clipped there is no colour information (class 0);
// with all three only near-neutral samples (the white line) match.
// When several samples match, the nearest (distance relative to its bound)
// wins, so classes never overlap: the result is one one-hot bit or 0.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/colour_space.h"
#include "vision/colour_class.h"

namespace robocop::vision {

enum class ModelKind { Bands, Chroma, Tutorial };

// The colour models, one registry: {kind, name, help}; the CLI's --model
// choices and help come from it.
struct ModelInfo {
  ModelKind kind;
  const char* name;
  const char* help;
};
std::span<const ModelInfo> colour_models();

const char* model_name(ModelKind m);
std::optional<ModelKind> parse_model(const std::string& name);

struct ColourSample {
  ColourClass cls = ColourClass::Criminal;
  std::array<double, 3> bgr{0.0, 0.0, 0.0};  // [levels 0..255], B G R
  std::optional<double> tolerance;           // overrides the set's tolerance
  std::optional<double> min_value;           // chroma: overrides the set's min_value
};

// Bands model: a class is a band of hue and saturation (HSV of the pixel's
// linear levels re-encoded by the power 1/2.2, so brightness changes neither)
// above a darkest brightest-channel level. Hue bounds may wrap through 0
// (hue_lo_deg > hue_hi_deg, e.g. 340..20).
struct ColourBand {
  ColourClass cls = ColourClass::Criminal;
  double hue_lo_deg = 0.0, hue_hi_deg = 360.0;  // [deg]
  double saturation_min = 0.0, saturation_max = 1.0;
  double min_value = 10.0;  // [linear levels] darkest max(B,G,R) given this class
  double min_chroma = 7.0;  // [linear levels] least max(B,G,R) − min(B,G,R) that carries this colour
};

struct ColourSet {
  ModelKind model = ModelKind::Chroma;
  // Tutorial: half-width of the BGR box [levels]. Chroma: L∞ half-width in
  // chromaticity (a fraction, 0..1).
  double tolerance = 0.07;
  double noise_margin = 6.0;  // Chroma: [levels]; bound widens by noise_margin/S
  double min_value = 10.0;    // Chroma: darkest max(B,G,R) given a class [levels]
                              // (10: 5σ of the simulated camera's read noise; the LUT cell 8..11 counts)
  double black_level = 0.0;   // Chroma: sensor offset subtracted first [levels]
  double saturation = 252.0;  // Chroma: a channel at or above this is clipped [levels]
                              // (252: the LUT cell 252..255 as a whole counts as clipped)
  std::vector<ColourSample> samples;  // chroma and tutorial models
  // The response the samples' levels were measured through: linear for the
  // built-in defaults (the paints' levels under full light), the camera's for
  // samples clicked on its images (robocop calibrate --response).
  bool samples_srgb = false;
  double samples_gamma = 1.0;
  Response samples_response() const { return {samples_srgb, samples_gamma}; }
  std::vector<ColourBand> bands;      // bands model
};

// What every caller passes for a camera already linear (the old renderer).
inline constexpr Response kLinearResponse{false, 1.0};

// Default tolerance of each model (tutorial: 10 levels; chroma: 0.07).
double default_tolerance(ModelKind m);

// Defaults tuned on the simulated arena (red criminals, green hostages, white
// line, door frames), for the given model.
ColourSet default_colours(ModelKind model = ModelKind::Chroma);

// A level (0..255) of a camera with `response` as linear light (0..255).
double linear_level(const Response& response, double level);

// The model's definition: class_bit() of the winning class, or 0, for the raw
// pixel (b, g, r) of a camera with `response`: the pixel and the samples are
// linearised first (the tutorial's box stays on raw levels, as the tutorial does it).
std::uint8_t classify_reference(const ColourSet& set, int b, int g, int r, const Response& response = kLinearResponse);

// The set made ready for a camera with `response`, once: the samples'
// levels linearised through samples_response() (the tutorial's: re-encoded
// into the camera's raw levels); and classify_reference() on such a set (what
// ColourLut::build() uses).
ColourSet linearised(const ColourSet& set, const Response& response);
std::uint8_t classify_linearised(const ColourSet& linear_set, const Response& response, int b, int g, int r);

// Throws InputError naming `what` if the set is unusable (no samples, a
// tolerance or value out of range, a non-finite number).
void validate_colours(const ColourSet& set, const std::string& what);

}  // namespace robocop::vision
