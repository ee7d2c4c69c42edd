// The real robot's camera: whatever cv::VideoCapture opens, set up for
// colour tracking and checked against the robot description.
//
// A source is a device index ("0"), a V4L2 device ("/dev/video2"), a video
// file, an image sequence ("frames/%04d.png") or a network stream
// ("http://phone:8080/video", "rtsp://..."). Opening it:
//  1. a device is asked for camera.width_px x height_px at camera.rate_hz;
//  2. the colour-tracking settings of the robot file's camera section are
//     set through VideoCapture properties in this order — auto exposure,
//     exposure, gain, auto white balance, white-balance temperature — and
//     each is read back: settings() says, per key, what was asked, what the
//     camera reports and whether it took it. A key at its "leave" value (-1)
//     is not touched; exposure and white_balance_k are set only when their
//     automatic mode is off. A file, a sequence or a stream has no camera
//     controls: every setting is reported as not applied, which is not an
//     error. V4L2 takes auto exposure as a menu: 1 = manual, 3 = aperture
//     priority (auto);
//  3. the first frame is read and must be 8-bit BGR of exactly
//     width_px x height_px: anything else is an InputError (the camera model
//     the vision ranges with would be wrong). Nothing is resized.
// A source that does not open, a file that does not exist, or no first frame
// is an InputError naming the source. A network stream opens with
// open_timeout_s and reads with read_timeout_s (FFmpeg), so a dead URL never
// hangs the caller for longer. Files and sequences are not paced here: the
// caller plays them at fps() (a file's own rate, or camera.rate_hz for a
// file that states none and for an image sequence); live sources deliver at
// their own rate.
#pragma once

#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include "robot/description.h"

namespace robocop::io {

enum class SourceKind { Device, File, Sequence, Stream };
const char* to_string(SourceKind kind);
// From the source text alone: digits or /dev/video* = device, "://" =
// stream, a '%' = image sequence, anything else = file.
SourceKind classify_source(const std::string& source);

struct CameraSetting {
  std::string key;       // the robot file's key, e.g. "auto_exposure"
  double wanted = 0.0;   // the value asked for (booleans as 0/1)
  double got = 0.0;      // what the camera reports afterwards (NaN: nothing)
  bool applied = false;
  std::string note;      // why not, or how the backend spells the value
};

struct CameraTimeouts {
  double open_timeout_s = 5.0;  // a network camera that does not answer by then is bad input
  double read_timeout_s = 2.0;  // a stream silent this long ends (a stall shorter than this is the loop's)
};

class CameraSource {
public:
  CameraSource(const std::string& source, const robot::CameraParams& camera, CameraTimeouts timeouts = {});

  const std::string& source() const { return source_; }
  SourceKind kind() const { return kind_; }
  bool live() const { return kind_ == SourceKind::Device || kind_ == SourceKind::Stream; }
  // Frames per second to play a file or sequence at; a live source's nominal rate.
  double fps() const { return fps_; }
  std::string backend() const;
  const std::vector<CameraSetting>& settings() const { return settings_; }

  // The next frame (the first call returns the frame read when opening);
  // false once the source has ended or failed (a frame of another size or
  // type ends it too); end_reason() then says which.
  bool read(cv::Mat& frame);
  const std::string& end_reason() const { return end_reason_; }

private:
  void open(const CameraTimeouts& timeouts);
  void apply_settings(const robot::CameraParams& camera);
  // Sets `property` to `value` and records the key as asked (`wanted`) and as read back.
  void set(const std::string& key, int property, double wanted, double value, const char* no_controls);
  void check_first_frame(const robot::CameraParams& camera);

  std::string source_;
  SourceKind kind_;
  cv::VideoCapture capture_;
  double fps_ = 0.0;
  std::vector<CameraSetting> settings_;
  cv::Mat first_;
  bool first_taken_ = false;
  int width_ = 0, height_ = 0;
  std::string end_reason_;
};

}  // namespace robocop::io
