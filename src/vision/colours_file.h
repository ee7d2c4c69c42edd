// Colours files: the YAML that calibration writes and detection reads.
//
//   format: robocop-colours
//   version: 1
//   model: chroma            # or: tutorial
//   tolerance: 0.07          # chroma: chromaticity L∞ half-width; tutorial: ±levels
//   noise_margin: 6          # chroma only [levels]
//   min_value: 24            # chroma only [levels]
//   black_level: 0           # chroma only [levels]
//   saturation: 252          # chroma only: clipped from this level [levels]
//   samples:
//     - class: criminal      # criminal | hostage | line | door
//       bgr: [40, 40, 200]
//       tolerance: 0.05      # optional, overrides the set's
//       min_value: 90        # optional (chroma), overrides the set's
//
// The reader is as strict as the arena reader (config/yaml_strict.h): unknown
// or duplicate keys, wrong types, quoted or non-finite numbers, a second YAML
// document, missing `samples` or `model`, values out of range, a black_level
// not below saturation, a chroma sample with no channel above black_level
// (black has no chromaticity), more than kMaxColourSamples samples or a file
// over kMaxColoursFileBytes are InputErrors whose message starts
// "<source>:<line>:<column>: <key>:" and says what was expected. Keys other
// than `samples` and `model` default to the model's defaults.
// parse_colours_yaml(colours_to_yaml(s)) == s; save_colours_file() writes
// atomically and throws std::runtime_error (naming the file and the reason)
// when it cannot, leaving any old file as it was.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "config/schema.h"
#include "vision/colour_model.h"

namespace robocop::vision {

// Calibration adds a sample a click; 256 is far beyond any arena's needs and
// bounds the LUT build (its cost grows with the sample count).
inline constexpr std::size_t kMaxColourSamples = 256;
inline constexpr std::uintmax_t kMaxColoursFileBytes = 256 * 1024;

// The set's numeric keys (noise_margin, min_value, black_level, saturation)
// as a field table; `model`, `tolerance` (ranged by the model) and the
// samples are read on their own.
std::span<const config::Field<ColourSet>> colour_set_fields();
// Each band's keys (the bands model).
std::span<const config::Field<ColourBand>> band_fields();

ColourSet parse_colours_yaml(const std::string& text, const std::string& source_name);
ColourSet load_colours_file(const std::string& path);
std::string colours_to_yaml(const ColourSet& set);
void save_colours_file(const ColourSet& set, const std::string& path);

}  // namespace robocop::vision
