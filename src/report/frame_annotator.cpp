#include "report/frame_annotator.h"

#include <algorithm>
#include <string>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "vision/colour_class.h"

namespace robocop::report {

namespace {

constexpr std::uint8_t kLineTint[3] = {255, 255, 0};  // cyan (BGR) over the line's pixels
constexpr unsigned kLineTintWeight = 115;      // of 256 (0.45): the floor's texture stays visible
const cv::Scalar kAimColour{0, 230, 255};      // yellow: line of fire and aim point
constexpr int kAimDash_px = 8;                 // dash and gap of the line of fire
constexpr int kAimCross_px = 22;               // the aim point's crosshair
const cv::Scalar kPanelColour{32, 28, 24};     // the panel under the frame
const cv::Scalar kPanelText{235, 235, 235};
const cv::Scalar kGaugeColour{120, 120, 120};
const cv::Scalar kGaugeMarker{255, 255, 0};    // the error's marker: the line's tint
constexpr int kGaugeMark_px = 6;               // the marker's radius and the centre tick's half height
constexpr int kGaugeRaise_px = 5;              // the gauge's bar sits this far above the text's baseline
const cv::Scalar kLostColour{60, 60, 255};     // "line lost" in red
constexpr int kPanelLeft_px = 10;              // the panel's text starts (and ends) this far from the edge
constexpr int kRow1_px = 26, kRow2_px = 54;    // the panel's two text baselines, from its top
constexpr int kGaugeLeft_px = 130;             // the gauge starts right of "line -12.3 mm"…
constexpr int kGaugeWidth_px = 160;            // …and is this long (± full scale)
constexpr double kStateFont = 0.75;            // the state: the biggest text of the panel
constexpr double kPanelFont = 0.5;

void tint_line(cv::Mat& img, const cv::Mat& mask) {
  if (mask.empty() || mask.size() != img.size() || mask.type() != CV_8UC1) return;
  for (int y = 0; y < img.rows; ++y) {
    std::uint8_t* p = img.ptr<std::uint8_t>(y);
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < img.cols; ++x) {
      if (!m[x]) continue;
      for (int c = 0; c < 3; ++c)
        p[3 * x + c] = static_cast<std::uint8_t>(
            ((256 - kLineTintWeight) * p[3 * x + c] + kLineTintWeight * kLineTint[c] + 128) >> 8);
    }
  }
}

const cv::Scalar kCriminalColour{60, 60, 255};  // the colours vision's overlays use (vision/overlay.cpp)
const cv::Scalar kHostageColour{60, 255, 60};
const cv::Scalar kLabelBack{0, 0, 0};
constexpr double kLabelFont = 0.45;
constexpr int kLabelPad_px = 3;
constexpr int kBoxMargin_px = 2;               // boxes drawn just outside the target: its edge pixels stay visible
constexpr int kBoxLine_px = 2;
constexpr int kCentroidCross_px = 10;

// "1 criminal 0.84 m" (the distance left out when vision could not range it).
std::string target_label(const vision::Target& t) {
  char s[64];
  if (t.distance_m > 0) std::snprintf(s, sizeof s, "%d %s %.2f m", t.number, vision::class_name(t.kind), t.distance_m);
  else std::snprintf(s, sizeof s, "%d %s", t.number, vision::class_name(t.kind));
  return s;
}

// The label's box: above the target if it fits, else below it; moved down
// until it overlaps no label placed before it.
cv::Rect place_label(const cv::Rect& box, cv::Size text, int baseline, const std::vector<cv::Rect>& taken,
                     cv::Size image) {
  const int h = text.height + baseline + 2 * kLabelPad_px, w = text.width + 2 * kLabelPad_px;
  const int x = std::clamp(box.x, 0, std::max(0, image.width - w));
  int y = box.y - h - 2 >= 0 ? box.y - h - 2 : box.y + box.height + 2;
  cv::Rect r(x, y, w, h);
  for (int tries = 0; tries < static_cast<int>(taken.size()) + 1; ++tries) {
    const auto hit = std::find_if(taken.begin(), taken.end(), [&](const cv::Rect& o) { return (o & r).area() > 0; });
    if (hit == taken.end()) break;
    r.y = hit->y + hit->height + 1;
  }
  r.y = std::clamp(r.y, 0, std::max(0, image.height - h));
  return r;
}

void draw_targets(cv::Mat& img, const std::vector<vision::Target>& targets, int k) {
  std::vector<cv::Rect> labels;
  for (const vision::Target& t : targets) {
    const cv::Scalar c = t.kind == vision::ColourClass::Criminal ? kCriminalColour : kHostageColour;
    const cv::Rect box(t.x * k - kBoxMargin_px, t.y * k - kBoxMargin_px, t.w * k + 2 * kBoxMargin_px,
                       t.h * k + 2 * kBoxMargin_px);
    cv::rectangle(img, box, c, kBoxLine_px);
    const cv::Point centre(static_cast<int>(std::lround(t.cx * k)), static_cast<int>(std::lround(t.cy * k)));
    cv::drawMarker(img, centre, c, cv::MARKER_CROSS, kCentroidCross_px, 1);
    const std::string text = target_label(t);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kLabelFont, 1, &baseline);
    const cv::Rect r = place_label(box, size, baseline, labels, img.size());
    labels.push_back(r);
    cv::rectangle(img, r, kLabelBack, cv::FILLED);
    cv::putText(img, text, {r.x + kLabelPad_px, r.y + kLabelPad_px + size.height}, cv::FONT_HERSHEY_SIMPLEX,
                kLabelFont, c, 1, cv::LINE_AA);
  }
}

void draw_aim(cv::Mat& img, const FrameOverlay& o, int k, int frame_rows) {
  const int cx = img.cols / 2;
  for (int y = 0; y < frame_rows; y += 2 * kAimDash_px)
    cv::line(img, {cx, y}, {cx, std::min(y + kAimDash_px, frame_rows - 1)}, kAimColour, 1);
  if (o.aimed < 0 || o.aimed >= static_cast<int>(o.targets.size())) return;
  const vision::Target& t = o.targets[static_cast<size_t>(o.aimed)];
  const cv::Point aim(cx, static_cast<int>(std::lround(t.cy * k)));
  cv::drawMarker(img, aim, kAimColour, cv::MARKER_CROSS, kAimCross_px, 2, cv::LINE_AA);
  cv::circle(img, aim, kAimCross_px / 2, kAimColour, 1, cv::LINE_AA);
}

void put(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour, int weight = 1) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, weight, cv::LINE_AA);
}

// Row 2, left: "line -0.9 mm" and a bar of ± full scale with the error's marker.
void draw_gauge(cv::Mat& img, const FrameOverlay& o, int baseline_y) {
  if (!o.has_line_error) {
    put(img, "line: -", {kPanelLeft_px, baseline_y}, kPanelFont, kPanelText);
    return;
  }
  char text[64];
  std::snprintf(text, sizeof text, "line %+.3g %s", o.line_error, o.line_error_unit.c_str());
  put(img, text, {kPanelLeft_px, baseline_y}, kPanelFont, o.line_seen ? kPanelText : kLostColour);
  const int y = baseline_y - kGaugeRaise_px, x0 = kGaugeLeft_px, x1 = x0 + kGaugeWidth_px, mid = (x0 + x1) / 2;
  cv::line(img, {x0, y}, {x1, y}, kGaugeColour, 2);
  cv::line(img, {mid, y - kGaugeMark_px}, {mid, y + kGaugeMark_px}, kGaugeColour, 1);
  const double f = std::clamp(o.line_error / std::max(o.line_full_scale, 1e-12), -1.0, 1.0);
  // + error = the line to the left of the robot: the marker goes left, as seen from behind.
  const int mx = mid - static_cast<int>(std::lround(f * kGaugeWidth_px / 2));
  cv::circle(img, {mx, y}, kGaugeMark_px, o.line_seen ? kGaugeMarker : kLostColour, cv::FILLED, cv::LINE_AA);
  if (!o.line_seen) put(img, "lost", {x1 + kPanelLeft_px, baseline_y}, kPanelFont, kLostColour);
}

void put_right(cv::Mat& img, const std::string& text, int baseline_y) {
  int base = 0;
  const cv::Size s = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kPanelFont, 1, &base);
  put(img, text, {img.cols - s.width - kPanelLeft_px, baseline_y}, kPanelFont, kPanelText);
}

// Row 1: the state, the status; row 2: the line gauge, what is in view.
void draw_panel(cv::Mat& img, const FrameOverlay& o, int top) {
  cv::rectangle(img, cv::Rect(0, top, img.cols, kAnnotatePanel_px), kPanelColour, cv::FILLED);
  put(img, o.state.empty() ? "-" : o.state, {kPanelLeft_px, top + kRow1_px}, kStateFont, kAimColour, 2);
  put_right(img, o.status, top + kRow1_px);
  draw_gauge(img, o, top + kRow2_px);
  int criminals = 0, hostages = 0;
  for (const vision::Target& t : o.targets) (t.kind == vision::ColourClass::Criminal ? criminals : hostages)++;
  char seen[64];
  std::snprintf(seen, sizeof seen, "in view: %d criminal%s, %d hostage%s", criminals, criminals == 1 ? "" : "s",
                hostages, hostages == 1 ? "" : "s");
  put_right(img, seen, top + kRow2_px);
}

}  // namespace

int annotate_scale(int width_px) {
  if (width_px <= 0) return 1;
  return std::max(1, (kAnnotateMinWidth_px + width_px - 1) / width_px);
}

cv::Mat annotate_frame(const cv::Mat& bgr, const FrameOverlay& o) {
  const int k = annotate_scale(bgr.cols);
  cv::Mat tinted = bgr.clone();
  tint_line(tinted, o.line_mask);
  cv::Mat out(bgr.rows * k + kAnnotatePanel_px, bgr.cols * k, CV_8UC3);
  cv::Mat view = out(cv::Rect(0, 0, bgr.cols * k, bgr.rows * k));
  if (k == 1) tinted.copyTo(view);
  else cv::resize(tinted, view, view.size(), 0, 0, cv::INTER_LINEAR);
  draw_aim(out, o, k, bgr.rows * k);
  cv::Mat frame_part = out(cv::Rect(0, 0, out.cols, bgr.rows * k));
  draw_targets(frame_part, o.targets, k);
  draw_panel(out, o, bgr.rows * k);
  return out;
}

}  // namespace robocop::report
