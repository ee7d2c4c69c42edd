#include "vision/overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace robocop::vision {

void draw_targets(cv::Mat& bgr, std::span<const Target> targets, OverlayStyle style) {
  for (const Target& t : targets) {
    const cv::Scalar colour = t.kind == ColourClass::Criminal ? cv::Scalar(60, 60, 255) : cv::Scalar(60, 255, 60);
    const cv::Point c(static_cast<int>(std::lround(t.cx)), static_cast<int>(std::lround(t.cy)));
    if (style == OverlayStyle::Rectangle) {
      cv::rectangle(bgr, cv::Rect(t.x - 2, t.y - 2, t.w + 4, t.h + 4), colour, 2);
    } else {
      const int r = static_cast<int>(std::lround(std::hypot(t.w, t.h) / 2.0)) + 3;
      cv::circle(bgr, c, r, colour, 2);
    }
    cv::drawMarker(bgr, c, colour, cv::MARKER_CROSS, 10, 1);
    char label[96];
    if (t.distance_m > 0.0)
      std::snprintf(label, sizeof label, "%d %s %.2fm %.0f%%", t.number, class_name(t.kind), t.distance_m,
                    100.0 * t.confidence);
    else
      std::snprintf(label, sizeof label, "%d %s %.0f%%", t.number, class_name(t.kind), 100.0 * t.confidence);
    const int ty = t.y - 6 > 12 ? t.y - 6 : std::min(t.y + t.h + 16, bgr.rows - 4);
    cv::putText(bgr, label, cv::Point(std::max(t.x - 2, 2), ty), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(bgr, label, cv::Point(std::max(t.x - 2, 2), ty), cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1,
                cv::LINE_AA);
  }
}

}  // namespace robocop::vision
