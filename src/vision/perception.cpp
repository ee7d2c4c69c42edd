#include "vision/perception.h"

#include <algorithm>
#include <stdexcept>

namespace robocop::vision {

Perception::Perception(const ColourSet& colours, const CameraModel& camera, const PerceptionOptions& options)
    : lut_(colours), camera_(camera), options_(options) {
  segmenter_.reserve(camera.width_px, camera.height_px);
  shapes_.reserve(camera.height_px);
  const auto pixels = static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px);
  targets_.reserve(pixels / static_cast<std::size_t>(std::max(options.targets.min_area, 1)) + 1);
  for (auto& v : by_class_) v.reserve(pixels / static_cast<std::size_t>(std::max(options.segment.min_area, 1)) + 1);
}

std::span<const Target> Perception::process(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols != camera_.width_px || bgr.rows != camera_.height_px)
    throw std::invalid_argument("Perception::process: expected a CV_8UC3 frame of the camera's size");
  segmenter_.process(bgr, lut_, options_.segment);
  targets_.clear();
  for (auto& v : by_class_) v.clear();
  const auto blobs = segmenter_.blobs();
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const Blob& b = blobs[i];
    by_class_[static_cast<std::size_t>(b.cls)].push_back(b);
    if (b.cls != ColourClass::Criminal && b.cls != ColourClass::Hostage) continue;
    if (b.area < options_.targets.min_area) continue;
    Shape shape;
    if (options_.targets.filter == ShapeFilter::Cylinder)
      shape = shapes_.analyse(b, segmenter_.runs_of(b), options_.targets.shape);
    Target t;
    if (evaluate_target(b, shape, camera_, options_.targets, t)) {
      t.blob = static_cast<int>(i);
      targets_.push_back(t);
    }
  }
  std::sort(targets_.begin(), targets_.end(), [](const Target& a, const Target& b) {
    return a.cx != b.cx ? a.cx < b.cx : a.cy < b.cy;
  });
  for (std::size_t i = 0; i < targets_.size(); ++i) targets_[i].number = static_cast<int>(i) + 1;
  return targets();
}

void Perception::mask(ColourClass c, cv::Mat& out) const {
  const cv::Mat& cls = classes();
  out.create(cls.rows, cls.cols, CV_8UC1);
  const std::uint8_t bit = class_bit(c);
  for (int y = 0; y < cls.rows; ++y) {
    const std::uint8_t* s = cls.ptr<std::uint8_t>(y);
    std::uint8_t* d = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < cls.cols; ++x) d[x] = (s[x] & bit) ? 255 : 0;
  }
}

}  // namespace robocop::vision
