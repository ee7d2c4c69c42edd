// Object-level colour: whether the thing a blob lies on is of its class.
//
// Pixels are classified one at a time with margins for sensor noise and
// JPEG's chroma error, so some pixels of an orange, a brown or a lime
// object fall in the red or the green class; a blob of them is still part
// of an orange, a brown or a lime thing. The blob's own pixels are the ones
// nearest the class, so their mean says little: the object's colour is the
// mean of the linear levels of every pixel in the blob's box whose colour is
// near the class (hue within near_margin_deg of its band, saturated as the
// band asks, bright enough to carry colour) — the whole orange, its redder
// and its yellower pixels alike, and not the white wall or the dark floor
// around it. Hue and saturation are read as the bands model reads a pixel
// (colour_bands.h: the linear levels re-encoded by 1/2.2, unchanged when the
// light scales). A target's object colour must fall in its class's object
// band:
//  * bands model: the class's pixel band (the wide paints' object means,
//    through white balance, JPEG and highlights, reach its margins);
//  * chroma model: the hues of the class's samples (built-in or clicked)
//    widened by a margin, and a saturation of at least a fraction of the
//    least saturated sample's: a one-click red at hue 0 rejects an orange at
//    12 degrees and a brown at -10 however many of their pixels pass;
//  * tutorial model: no test (the tutorial's method, as it is).
// Pixels with a clipped channel are left out (their hue is wrong); an object
// with too few left (a sweet or a near cylinder clipped by the light) is not
// judged. Whether a pixel is near a class is looked up per 6-bit cell of
// B, G, R (as the colour table's); large boxes are sampled on a grid of at
// most 256 points.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/colour_model.h"

namespace robocop::vision {

struct ObjectBand {
  ColourClass cls = ColourClass::Criminal;
  double hue_lo_deg = 0.0, hue_hi_deg = 360.0;  // [deg]; lo > hi wraps through 0
  double saturation_min = 0.0;                  // of the mean colour
};

// The band each target class's mean colour must fall in (above); a class
// without one is not tested.
std::vector<ObjectBand> object_bands(const ColourSet& set);

// Reads frames of one camera: its raw level -> linear level table.
class ObjectColour {
public:
  ObjectColour(const ColourSet& set, const std::array<float, 256>& linear);
  // Whether the object under box (x, y, w, h) of `bgr`, of a blob of
  // `area` pixels, is of class `cls` (true for a class with no object band,
  // and for one too clipped to judge).
  bool ok(const cv::Mat& bgr, ColourClass cls, int x, int y, int w, int h, long area) const;
  // Its object colour: mean linear B, G, R (zeros: no pixel near the class);
  // `judged`: how many of the box's pixels it is the mean of (estimated on a grid).
  std::array<double, 3> mean(const cv::Mat& bgr, ColourClass cls, int x, int y, int w, int h,
                             long* judged = nullptr) const;

private:
  std::vector<ObjectBand> bands_;
  std::array<float, 256> linear_;
  // Per 6-bit cell of B, G, R (as ColourLut's, at its representative
  // colour): the class bits whose near band the cell is in.
  std::vector<std::uint8_t> near_cells_;
  double clip_level_;                  // [raw levels] the set's `saturation`: a channel here is clipped
};


}  // namespace robocop::vision
