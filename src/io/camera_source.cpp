// The real robot's camera, see camera_source.h.
#include "io/camera_source.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>

#include "common/errors.h"

namespace robocop::io {

namespace {

// V4L2_CID_EXPOSURE_AUTO's menu as OpenCV's V4L2 backend passes it through.
constexpr double kV4l2ExposureManual = 1.0;
constexpr double kV4l2ExposureAperturePriority = 3.0;
// A read-back value within this of the request counts as taken (backends
// report integer controls as doubles).
constexpr double kReadBackTolerance = 0.5;
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

int ms(double s) { return static_cast<int>(std::lround(s * 1000.0)); }

}  // namespace

const char* to_string(SourceKind kind) {
  switch (kind) {
    case SourceKind::Device: return "camera device";
    case SourceKind::File: return "video file";
    case SourceKind::Sequence: return "image sequence";
    case SourceKind::Stream: return "network stream";
  }
  return "?";
}

SourceKind classify_source(const std::string& source) {
  if (all_digits(source) || source.rfind("/dev/video", 0) == 0) return SourceKind::Device;
  if (source.find("://") != std::string::npos) return SourceKind::Stream;
  if (source.find('%') != std::string::npos) return SourceKind::Sequence;
  return SourceKind::File;
}

CameraSource::CameraSource(const std::string& source, const robot::CameraParams& camera, CameraTimeouts timeouts)
    : source_(source), kind_(classify_source(source)) {
  if (source.empty()) throw InputError("--camera: empty source");
  if (kind_ == SourceKind::File && !std::filesystem::is_regular_file(source))
    throw InputError("camera '" + source + "': no such video file (a device is a number or /dev/videoN, a stream a URL)");
  open(timeouts);
  if (kind_ == SourceKind::Device) {
    capture_.set(cv::CAP_PROP_FRAME_WIDTH, camera.width_px);
    capture_.set(cv::CAP_PROP_FRAME_HEIGHT, camera.height_px);
    capture_.set(cv::CAP_PROP_FPS, camera.rate_hz);
  }
  // A file states its rate; OpenCV's image-sequence reader reports 1 for any
  // sequence, so a sequence plays at the robot file's rate.
  const double reported = kind_ == SourceKind::Sequence ? 0.0 : capture_.get(cv::CAP_PROP_FPS);
  fps_ = (std::isfinite(reported) && reported > 0.0) ? reported : camera.rate_hz;
  apply_settings(camera);
  check_first_frame(camera);
}

void CameraSource::open(const CameraTimeouts& timeouts) {
  bool ok = false;
  try {
    if (kind_ == SourceKind::Device && all_digits(source_)) {
      ok = capture_.open(std::stoi(source_), cv::CAP_V4L2);
    } else if (kind_ == SourceKind::Device) {
      ok = capture_.open(source_, cv::CAP_V4L2);
    } else if (kind_ == SourceKind::Stream) {
      ok = capture_.open(source_, cv::CAP_FFMPEG,
                         {cv::CAP_PROP_OPEN_TIMEOUT_MSEC, ms(timeouts.open_timeout_s), cv::CAP_PROP_READ_TIMEOUT_MSEC,
                          ms(timeouts.read_timeout_s)});
    } else if (kind_ == SourceKind::Sequence) {
      ok = capture_.open(source_, cv::CAP_IMAGES);
    } else {
      ok = capture_.open(source_, cv::CAP_ANY);
    }
  } catch (const std::exception& e) {
    throw InputError("camera '" + source_ + "' (" + to_string(kind_) + "): does not open: " + e.what());
  }
  if (!ok || !capture_.isOpened())
    throw InputError("camera '" + source_ + "' (" + to_string(kind_) + "): does not open" +
                     (kind_ == SourceKind::Stream ? " within " + std::to_string(ms(timeouts.open_timeout_s)) + " ms" : ""));
}

std::string CameraSource::backend() const {
  try {
    return capture_.getBackendName();
  } catch (const std::exception&) {
    return "unknown";
  }
}

void CameraSource::set(const std::string& key, int property, double wanted, double value, const char* no_controls) {
  CameraSetting s;
  s.key = key;
  s.wanted = wanted;
  const bool accepted = capture_.set(property, value);
  s.got = capture_.get(property);
  if (!accepted && (s.got == 0.0 || !std::isfinite(s.got))) s.got = kNoValue;  // nothing there to report
  s.applied = !no_controls && accepted && std::isfinite(s.got) && std::fabs(s.got - value) <= kReadBackTolerance;
  if (!s.applied) s.note = no_controls ? no_controls : (accepted ? "the camera reports another value" : "the camera refused it");
  settings_.push_back(s);
}

void CameraSource::apply_settings(const robot::CameraParams& c) {
  const char* none = nullptr;
  if (kind_ == SourceKind::File) none = "a video file has no camera controls";
  if (kind_ == SourceKind::Sequence) none = "an image sequence has no camera controls";
  if (kind_ == SourceKind::Stream) none = "a network stream's controls are the sender's (set them in its app)";
  set("auto_exposure", cv::CAP_PROP_AUTO_EXPOSURE, c.auto_exposure ? 1.0 : 0.0,
      c.auto_exposure ? kV4l2ExposureAperturePriority : kV4l2ExposureManual, none);
  CameraSetting& ae = settings_.back();
  if (!none && std::isfinite(ae.got)) {
    // Any automatic mode of the menu (0, 2, 3) is "auto" for this key.
    ae.applied = (ae.got == kV4l2ExposureManual) != c.auto_exposure;
    ae.note = ae.got == kV4l2ExposureManual ? "V4L2 menu 1: manual" : "V4L2 menu " + std::to_string(std::lround(ae.got)) + ": automatic";
  }
  if (!c.auto_exposure && c.exposure >= 0.0) set("exposure", cv::CAP_PROP_EXPOSURE, c.exposure, c.exposure, none);
  if (c.gain >= 0.0) set("gain", cv::CAP_PROP_GAIN, c.gain, c.gain, none);
  const double wb = c.auto_white_balance ? 1.0 : 0.0;
  set("auto_white_balance", cv::CAP_PROP_AUTO_WB, wb, wb, none);
  if (!c.auto_white_balance && c.white_balance_k >= 0.0)
    set("white_balance_k", cv::CAP_PROP_WB_TEMPERATURE, c.white_balance_k, c.white_balance_k, none);
}

void CameraSource::check_first_frame(const robot::CameraParams& camera) {
  if (!capture_.read(first_) || first_.empty())
    throw InputError("camera '" + source_ + "' (" + to_string(kind_) + "): opened but gave no frame");
  if (first_.type() != CV_8UC3)
    throw InputError("camera '" + source_ + "': frames are not 8-bit BGR (" + std::to_string(first_.channels()) +
                     " channels, depth " + std::to_string(first_.depth()) + ")");
  width_ = first_.cols;
  height_ = first_.rows;
  if (first_.cols != camera.width_px || first_.rows != camera.height_px) {
    throw InputError("camera '" + source_ + "' gives " + std::to_string(first_.cols) + "x" +
                     std::to_string(first_.rows) + " frames, the robot file's camera is " +
                     std::to_string(camera.width_px) + "x" + std::to_string(camera.height_px) +
                     ": set camera.width_px/height_px (and hfov_deg) to the camera's, or choose a camera mode of "
                     "that size; frames are never resized (the vision ranges targets with that camera model)");
  }
}

bool CameraSource::read(cv::Mat& frame) {
  if (!first_taken_) {
    first_taken_ = true;
    frame = first_;
    first_.release();
    return true;
  }
  if (!capture_.read(frame) || frame.empty()) {
    end_reason_ = live() ? "the camera gave no frame (unplugged, or the stream closed)" : "end of the " + std::string(to_string(kind_));
    return false;
  }
  if (frame.type() != CV_8UC3 || frame.cols != width_ || frame.rows != height_) {
    end_reason_ = "a frame of " + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) + " type " +
                  std::to_string(frame.type()) + " after frames of " + std::to_string(width_) + "x" + std::to_string(height_);
    return false;
  }
  return true;
}

}  // namespace robocop::io
