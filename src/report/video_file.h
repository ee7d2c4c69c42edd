// The recorded video (MJPG in AVI), encoded on a thread of its own so that a
// run's loop pays for a frame's copy into a queue, not for its encoding
// (about 4 ms a 640x544 frame on the 2-core machine: an eighth of a 30 Hz
// camera's period).
//
// Frames are encoded in the order given; write() blocks only while
// kVideoQueueFrames frames wait. The file grows under a temporary name
// (NAME.tmp.avi: the extension tells OpenCV the container) and finish()
// renames it into place once every frame is written. The first frame fixes
// the size; later frames of another size are resized to it. FFmpeg's MJPEG
// encoder is used where OpenCV has it (a third of the bytes of OpenCV's own
// at the same look), else OpenCV's own at kVideoQuality. An encoder error is
// thrown by the next write() or by finish(); a VideoFile destroyed before
// finish() stops its thread and deletes the temporary file.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace robocop::report {

inline constexpr int kVideoQueueFrames = 8;  // ~0.25 s at 30 Hz: rides out a slow frame, bounds the memory
inline constexpr int kVideoQuality = 60;     // OpenCV's own MJPG writer: text stays sharp, 3/4 the bytes of 95

class VideoFile {
public:
  VideoFile(std::string path, double frame_rate_hz);
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  // Queues the frame (shares its pixels: the caller must not change them afterwards).
  void write(const cv::Mat& frame);
  // Waits for every frame, closes the file and renames it to the path.
  void finish();

private:
  void encode_loop();
  void open(cv::Size size);
  void stop();

  std::string path_, tmp_;
  double rate_hz_;
  std::unique_ptr<cv::VideoWriter> writer_;
  cv::Size size_;
  std::deque<cv::Mat> queue_;
  std::mutex mutex_;
  std::condition_variable changed_;
  bool closing_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace robocop::report
