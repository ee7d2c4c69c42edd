// The camera's sensor and encoder, after the optics: what turns the light on
// each pixel into the 8-bit levels a webcam delivers.
//
// Per frame, in order: the exposure gain (1 with auto exposure off) and the
// white balance's per-channel gains (1 with it off) multiply the light;
// noise of standard deviation gain · sqrt(read² + shot_gain · level) is added
// (the gain amplifies the sensor's read and shot noise alike); the response
// (sRGB, or a power law; linear keeps the old renderer's levels bit for bit)
// encodes the result through a 4096-entry table (1/16 level steps) into 8
// bits. After the frame, auto exposure moves its gain towards the one that
// brings the frame's mean linear level to middle grey, and grey-world white
// balance moves each channel's gain towards the one that makes the channels'
// means equal, both in the log domain with time constants exposure_lag_s and
// white_balance_lag_s at the camera's frame rate: a camera turning into a
// brighter room is over-exposed for a few frames, as real ones are. Then, on
// the finished image: motion blur along the rows while the robot turns (the
// image moves |yaw rate| · exposure_time_s · focal length pixels during the
// shutter time; a box filter on the encoded image stands in for the blur of
// the light), and JPEG compression at jpeg_quality through OpenCV's encoder
// (4:2:0 chroma, as MJPEG webcams stream). Quantising a row allocates
// nothing; JPEG allocates its buffer once.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "common/colour_space.h"
#include "common/rng.h"
#include "robot/description.h"
#include "sim/arena.h"

namespace robocop::sim {

class CameraSensor {
public:
  CameraSensor(const robot::CameraParams& camera, const Lighting& light);

  // `n` standard normal numbers for a row of up to 3 × width values: a
  // stretch of a fixed table (seeded by the image size) at an offset drawn
  // from `rng`, one draw a row.
  const float* noise_row(Rng& rng) const;
  // Noise, gains and encoding of one row of n packed B, G, R linear levels
  // (noise-free) into `out`; `noise` holds n standard normal numbers.
  void quantise_row(const float* linear, const float* noise, std::uint8_t* out, int n);
  // The same, bit for bit, by the plain loop alone (camera_quantise.h): the
  // reference renderer's, so that the benchmark's peer stays today's code.
  void quantise_row_reference(const float* linear, const float* noise, std::uint8_t* out, int n);
  // Ends a frame of `pixels` pixels: auto exposure and white balance adjust.
  void end_frame(long pixels);
  // Motion blur for a yaw rate [rad/s] at focal length `focal_px`, then JPEG.
  void finish(cv::Mat& bgr, double yaw_rate_radps, double focal_px);

  double exposure_gain() const { return exposure_; }

private:
  void update_gains();
  void quantise(const float* linear, const float* noise, std::uint8_t* out, int n, bool vector);

  robot::CameraParams camera_;
  float read2_, shot_;
  bool linear_;                        // a linear response: rounding as the old renderer
  std::vector<std::uint8_t> encode_;   // 4096 entries: linear level · 16 -> 8-bit level
  double exposure_ = 1.0;              // auto exposure's gain
  std::array<double, 3> balance_{1.0, 1.0, 1.0};  // white balance's per-channel gains, B G R
  std::array<float, 3> gains_{1.0f, 1.0f, 1.0f};  // exposure · balance, this frame's
  std::array<double, 3> sums_{0.0, 0.0, 0.0};     // this frame's sum of noise-free light per channel
  std::vector<float> gain_row_;        // gains_ repeated along a row (B G R B G R ...), for the vector loop
  std::vector<float> noise_;           // standard normal table
  std::vector<std::uint8_t> jpeg_;
  cv::Mat blurred_;
};

}  // namespace robocop::sim
