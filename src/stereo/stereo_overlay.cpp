#include "stereo/stereo_overlay.h"

#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace robocop::stereo {

namespace {

const cv::Scalar kCriminal(40, 40, 230), kHostage(40, 200, 40), kUnmatched(160, 160, 160);  // BGR
const cv::Scalar kEpipolar(200, 160, 0), kMatchLine(0, 220, 255), kText(255, 255, 255);
constexpr double kFontScale = 0.45;

// A target's box in the rectified image (continuous edges), OpenCV's pixel centres.
cv::Rect2d rectified_box(const RectifiedRig& rig, Side s, const vision::Target& t) {
  const cv::Point2d a = rig.rectify_ideal(s, {t.x - 0.5, t.y - 0.5});
  const cv::Point2d b = rig.rectify_ideal(s, {t.x + t.w - 0.5, t.y + t.h - 0.5});
  return {a, b};
}

cv::Scalar colour_of(vision::ColourClass k) { return k == vision::ColourClass::Criminal ? kCriminal : kHostage; }

void draw_box(cv::Mat& img, const cv::Rect2d& r, int dx, const cv::Scalar& c) {
  cv::rectangle(img, cv::Point(static_cast<int>(r.x) + dx, static_cast<int>(r.y)),
                cv::Point(static_cast<int>(r.x + r.width) + dx, static_cast<int>(r.y + r.height)), c, 2);
}

}  // namespace

void draw_stereo(const RectifiedRig& rig, const cv::Mat& left_bgr, const cv::Mat& right_bgr,
                 std::span<const RangedTarget> ranged, std::span<const vision::Target> right, cv::Mat& out) {
  const int w = left_bgr.cols, h = left_bgr.rows;
  out.create(h, 2 * w, CV_8UC3);
  cv::Mat l = out(cv::Rect(0, 0, w, h)), r = out(cv::Rect(w, 0, w, h));
  rig.rectify_image(Side::Left, left_bgr, l);
  rig.rectify_image(Side::Right, right_bgr, r);
  for (int y = kEpipolarStepPx / 2; y < h; y += kEpipolarStepPx) cv::line(out, {0, y}, {2 * w - 1, y}, kEpipolar, 1);
  std::vector<bool> matched(right.size(), false);
  for (const RangedTarget& t : ranged) {
    const cv::Rect2d lb = rectified_box(rig, Side::Left, t.target);
    draw_box(out, lb, 0, t.right >= 0 ? colour_of(t.target.kind) : kUnmatched);
    char label[64];
    if (t.ranged) std::snprintf(label, sizeof label, "%d: %.2f+-%.2f m", t.target.number, t.p_m.z, t.sigma_z_m);
    else std::snprintf(label, sizeof label, "%d: ?", t.target.number);
    // Odd numbers above the box, even ones below: neighbours' labels do not overlap.
    const int y = t.target.number % 2 ? std::max(12, static_cast<int>(lb.y) - 4)
                                      : std::min(h - 4, static_cast<int>(lb.y + lb.height) + 14);
    cv::putText(out, label, cv::Point(static_cast<int>(lb.x), y),
                cv::FONT_HERSHEY_SIMPLEX, kFontScale, kText, 1, cv::LINE_AA);
    if (t.right < 0) continue;
    matched[static_cast<std::size_t>(t.right)] = true;
    const cv::Rect2d rb = rectified_box(rig, Side::Right, right[static_cast<std::size_t>(t.right)]);
    draw_box(out, rb, w, colour_of(t.target.kind));
    cv::line(out, cv::Point(static_cast<int>(lb.x + lb.width / 2), static_cast<int>(lb.y + lb.height / 2)),
             cv::Point(static_cast<int>(rb.x + rb.width / 2) + w, static_cast<int>(rb.y + rb.height / 2)), kMatchLine,
             1, cv::LINE_AA);
  }
  for (std::size_t j = 0; j < right.size(); ++j)
    if (!matched[j]) draw_box(out, rectified_box(rig, Side::Right, right[j]), w, kUnmatched);
}

}  // namespace robocop::stereo
