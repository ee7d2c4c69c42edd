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
// The reader is strict: unknown or duplicate keys, wrong types, missing
// `samples` or `model`, values out of range (validate_colours()) are
// InputErrors whose message starts "<source>:<line>:<column>: <key>:" and says
// what was expected. Keys other than `samples` and `model` default to the
// model's defaults. parse_colours_yaml(colours_to_yaml(s)) == s.
#pragma once

#include <string>

#include "vision/colour_model.h"

namespace robocop::vision {

ColourSet parse_colours_yaml(const std::string& text, const std::string& source_name);
ColourSet load_colours_file(const std::string& path);
std::string colours_to_yaml(const ColourSet& set);
// Throws InputError when the file cannot be written.
void save_colours_file(const ColourSet& set, const std::string& path);

}  // namespace robocop::vision
