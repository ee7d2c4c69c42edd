#include "sim/camera_sensor.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/camera_quantise.h"

namespace robocop::sim {

namespace {

constexpr int kNoiseTableSize = 1 << 16;   // offsets a row's noise may start at
// Auto exposure aims the frame's mean linear level at middle grey (18 % of
// full scale, 118 in sRGB), as webcams' metering does.
constexpr double kExposureTarget_levels = 0.18 * 255.0;
// A webcam's exposure and gain reach about 8x above a room-lit setting (beyond
// that a dark room stays dark and noisy) and 1/8 below it.
constexpr double kMaxExposureGain = 8.0;
constexpr double kMinExposureGain = 0.125;
// Grey-world white balance corrects a cast of up to 2x either way.
constexpr double kMaxBalanceGain = 2.0;

double lag_step(double lag_s, double rate_hz) {
  return lag_s <= 0.0 ? 1.0 : 1.0 - std::exp(-1.0 / (rate_hz * lag_s));
}

}  // namespace

CameraSensor::CameraSensor(const robot::CameraParams& camera, const Lighting& light)
    : camera_(camera),
      read2_(static_cast<float>(light.read_noise_dn * light.read_noise_dn)),
      shot_(static_cast<float>(light.shot_noise_gain)),
      encode_(kEncodeSize) {
  const Response response{camera.srgb, camera.gamma};
  linear_ = response.linear();
  for (int i = 0; i < kEncodeSize; ++i) {
    const double level = std::round(255.0 * encode(response, (i + 0.5) / kEncodeSteps / 255.0));
    encode_[static_cast<size_t>(i)] = static_cast<std::uint8_t>(std::clamp(level, 0.0, 255.0));
  }
  Rng noise_rng(0x5eedc0ffee ^ static_cast<std::uint64_t>(camera.width_px * 7919 + camera.height_px));
  noise_.resize(static_cast<size_t>(kNoiseTableSize + 3 * camera.width_px));
  for (float& n : noise_) n = static_cast<float>(noise_rng.normal());
}

const float* CameraSensor::noise_row(Rng& rng) const {
  return &noise_[static_cast<size_t>(rng.uniform_int(0, kNoiseTableSize - 1))];
}

void CameraSensor::quantise_row(const float* linear, const float* noise, std::uint8_t* out, int n) {
  quantise(linear, noise, out, n, true);
}

void CameraSensor::quantise_row_reference(const float* linear, const float* noise, std::uint8_t* out, int n) {
  quantise(linear, noise, out, n, false);
}

void CameraSensor::quantise(const float* linear, const float* noise, std::uint8_t* out, int n, bool vector) {
  if (gain_row_.size() < static_cast<size_t>(n)) {
    gain_row_.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) gain_row_[static_cast<size_t>(i)] = gains_[static_cast<size_t>(i % 3)];
  }
  if (camera_.auto_exposure || camera_.auto_white_balance)
    for (int i = 0; i < n; ++i) sums_[static_cast<size_t>(i % 3)] += linear[i];
  const QuantiseArgs args{linear, noise, gain_row_.data(), read2_, shot_, linear_ ? nullptr : encode_.data()};
  if (vector && quantise_avx2(args, out, n)) return;
  quantise_plain(args, out, 0, n);
}

void CameraSensor::end_frame(long pixels) {
  if (pixels <= 0) return;
  const double mean[3] = {sums_[0] / static_cast<double>(pixels), sums_[1] / static_cast<double>(pixels),
                          sums_[2] / static_cast<double>(pixels)};
  sums_ = {0.0, 0.0, 0.0};
  const double grey = (mean[0] + mean[1] + mean[2]) / 3.0;
  if (camera_.auto_exposure) {
    const double want = grey > 0.0 ? std::clamp(kExposureTarget_levels / grey, kMinExposureGain, kMaxExposureGain)
                                   : kMaxExposureGain;
    const double a = lag_step(camera_.exposure_lag_s, camera_.rate_hz);
    exposure_ = std::exp(std::log(exposure_) + a * (std::log(want) - std::log(exposure_)));
  }
  if (camera_.auto_white_balance) {
    const double a = lag_step(camera_.white_balance_lag_s, camera_.rate_hz);
    for (size_t ch = 0; ch < 3; ++ch) {
      const double want =
          mean[ch] > 0.0 ? std::clamp(grey / mean[ch], 1.0 / kMaxBalanceGain, kMaxBalanceGain) : 1.0;
      balance_[ch] = std::exp(std::log(balance_[ch]) + a * (std::log(want) - std::log(balance_[ch])));
    }
  }
  update_gains();
}

void CameraSensor::update_gains() {
  for (size_t ch = 0; ch < 3; ++ch) gains_[ch] = static_cast<float>(exposure_ * balance_[ch]);
  for (size_t i = 0; i < gain_row_.size(); ++i) gain_row_[i] = gains_[i % 3];
}

void CameraSensor::finish(cv::Mat& bgr, double yaw_rate_radps, double focal_px) {
  const double blur_px = std::fabs(yaw_rate_radps) * camera_.exposure_time_s * focal_px;
  const int kernel = static_cast<int>(std::lround(blur_px));
  if (kernel >= 2) {
    cv::blur(bgr, blurred_, cv::Size(kernel, 1), cv::Point(-1, -1), cv::BORDER_REPLICATE);
    blurred_.copyTo(bgr);
  }
  if (camera_.jpeg_quality > 0) {
    cv::imencode(".jpg", bgr, jpeg_, {cv::IMWRITE_JPEG_QUALITY, camera_.jpeg_quality});
    cv::imdecode(jpeg_, cv::IMREAD_COLOR, &bgr);
  }
}

}  // namespace robocop::sim
