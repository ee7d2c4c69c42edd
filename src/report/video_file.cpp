#include "report/video_file.h"

#include <filesystem>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio/registry.hpp>

namespace robocop::report {

VideoFile::VideoFile(std::string path, double frame_rate_hz)
    : path_(std::move(path)),
      tmp_(std::filesystem::path(path_).replace_extension(".tmp.avi").string()),
      rate_hz_(frame_rate_hz),
      thread_(&VideoFile::encode_loop, this) {}

VideoFile::~VideoFile() {
  stop();
  if (!finished_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void VideoFile::stop() {
  {
    const std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (writer_) writer_->release();
}

void VideoFile::open(cv::Size size) {
  size_ = size;
  const int fourcc = cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
  if (cv::videoio_registry::hasBackend(cv::CAP_FFMPEG))
    writer_ = std::make_unique<cv::VideoWriter>(tmp_, cv::CAP_FFMPEG, fourcc, rate_hz_, size_);
  if (!writer_ || !writer_->isOpened()) {
    writer_ = std::make_unique<cv::VideoWriter>(tmp_, cv::CAP_OPENCV_MJPEG, fourcc, rate_hz_, size_);
    writer_->set(cv::VIDEOWRITER_PROP_QUALITY, kVideoQuality);
  }
  if (!writer_->isOpened()) throw std::runtime_error(tmp_ + ": cannot open the video writer");
}

void VideoFile::encode_loop() {
  for (;;) {
    cv::Mat frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, and nothing left
      frame = queue_.front();
    }
    try {
      if (!error_) {
        if (!writer_) open(frame.size());
        if (frame.size() == size_) {
          writer_->write(frame);
        } else {
          cv::Mat fitted;
          cv::resize(frame, fitted, size_);
          writer_->write(fitted);
        }
      }
    } catch (...) {
      const std::lock_guard lock(mutex_);
      error_ = std::current_exception();
    }
    {
      const std::lock_guard lock(mutex_);
      queue_.pop_front();
    }
    changed_.notify_all();
  }
}

void VideoFile::write(const cv::Mat& frame) {
  std::unique_lock lock(mutex_);
  if (error_) std::rethrow_exception(error_);
  changed_.wait(lock, [&] { return queue_.size() < static_cast<size_t>(kVideoQueueFrames) || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(frame);
  lock.unlock();
  changed_.notify_all();
}

void VideoFile::finish() {
  stop();
  if (error_) std::rethrow_exception(error_);
  if (!writer_) return;  // no frame: no file
  std::filesystem::rename(tmp_, path_);
  finished_ = true;
}

}  // namespace robocop::report
