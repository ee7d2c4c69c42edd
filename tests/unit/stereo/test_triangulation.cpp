// Each of the tutorial's closed forms against OpenCV's general path
// (stereoRectify + triangulatePoints, RectifiedRig) on synthetic points seen
// through a known rig: parallel, verged by φ about Y, turned about X and
// rolled about the axis; and degenerate geometry flagged, never a number.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/rng.h"
#include "stereo/rectified_rig.h"
#include "stereo/triangulation.h"

namespace robocop::stereo {
namespace {

constexpr double kFocalPx = 554.2562584220407;  // 640 px wide, 60° field: 320 / tan 30°
constexpr double kCx = 319.5, kCy = 239.5;      // OpenCV's centre of a 640×480 image
constexpr double kBaselineM = 0.06;
constexpr double kDeg = std::numbers::pi / 180.0;

StereoCalibration rig(const cv::Matx33d& r) {
  StereoCalibration c;
  c.width_px = 640;
  c.height_px = 480;
  c.k_left = c.k_right = cv::Matx33d(kFocalPx, 0, kCx, 0, kFocalPx, kCy, 0, 0, 1);
  c.r = r;
  c.t = -(r * cv::Vec3d(kBaselineM, 0, 0));  // the right camera's centre at (b, 0, 0)
  return c;
}

// A point 0.3–5 m ahead, within the left camera's view.
cv::Point3d random_point(Rng& rng) {
  const double z = rng.uniform(0.3, 5.0);
  return {z * rng.uniform(-0.5, 0.5), z * rng.uniform(-0.35, 0.35), z};
}

// Image point from the principal point [px] of p (left frame) in the camera turned by r at centre c.
ImagePoint seen(const cv::Point3d& p, const cv::Matx33d& r, const cv::Vec3d& c) {
  const cv::Vec3d q = r * (cv::Vec3d(p.x, p.y, p.z) - c);
  return {kFocalPx * q[0] / q[2], kFocalPx * q[1] / q[2]};
}

void expect_point(const Range& got, const cv::Point3d& want, double tol_m) {
  ASSERT_TRUE(got.ranged) << got.why;
  EXPECT_NEAR(got.p.x, want.x, tol_m);
  EXPECT_NEAR(got.p.y, want.y, tol_m);
  EXPECT_NEAR(got.p.z, want.z, tol_m);
}

// Both closed-form inputs and OpenCV's rectified pair for one point.
void expect_opencv_agrees(const RectifiedRig& r, ImagePoint left, ImagePoint right, const cv::Point3d& want) {
  const cv::Point2d l = r.rectify_raw(Side::Left, {left.x + kCx, left.y + kCy});
  const cv::Point2d rr = r.rectify_raw(Side::Right, {right.x + kCx, right.y + kCy});
  expect_point(r.triangulate_opencv(l, rr), want, 1e-6 * want.z);
  expect_point(r.triangulate(l, rr), want, 1e-6 * want.z);
}

TEST(Triangulation, ParallelIsTheTutorialsFormAndOpenCvsPath) {
  const RectifiedRig general(rig(cv::Matx33d::eye()));
  EXPECT_NEAR(general.focal_px(), kFocalPx, 1e-6);
  EXPECT_NEAR(general.baseline_m(), kBaselineM, 1e-12);
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const cv::Point3d p = random_point(rng);
    const ImagePoint l = seen(p, cv::Matx33d::eye(), {0, 0, 0});
    const ImagePoint r = seen(p, cv::Matx33d::eye(), {kBaselineM, 0, 0});
    // Z = b·f / (xL − xR), X = xL·Z / f, Y = yL·Z / f.
    expect_point(triangulate_parallel(l, r.x, kBaselineM, kFocalPx), p, 1e-9 * p.z);
    expect_opencv_agrees(general, l, r, p);
  }
}

TEST(Triangulation, VergedTutorialFormIsParaxialAndRotatedFormIsExact) {
  const double phi = 3.0 * kDeg;
  const cv::Matx33d r = rig_rotation(phi, 0.0, 0.0);
  const RectifiedRig general(rig(r));
  // The fixation point (0, 0, b / tan φ) is seen at the centre of both images.
  const cv::Point3d fixation(0, 0, kBaselineM / std::tan(phi));
  EXPECT_NEAR(seen(fixation, r, {kBaselineM, 0, 0}).x, 0.0, 1e-9);
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const cv::Point3d p = random_point(rng);
    const ImagePoint left = seen(p, cv::Matx33d::eye(), {0, 0, 0}), right = seen(p, r, {kBaselineM, 0, 0});
    expect_point(triangulate_rotated(left, right, r, kBaselineM, kFocalPx), p, 1e-9 * p.z);
    expect_opencv_agrees(general, left, right, p);
    // The tutorial's Z = b·f / (xL − xR + f·b / Zo) takes xR as f·(tan α + tan φ);
    // it is f·tan(α + φ), e more: Z = b·f / (b·f / Z − e), exactly.
    const double alpha = std::atan((p.x - kBaselineM) / p.z);
    const double e = kFocalPx * (std::tan(alpha + phi) - std::tan(alpha) - std::tan(phi));
    EXPECT_NEAR(std::abs(e), verged_error_bound_px(kFocalPx, phi, alpha), 1e-12);
    const Range tut = triangulate_verged(left, right.x, kBaselineM, kFocalPx, phi);
    ASSERT_TRUE(tut.ranged) << tut.why;
    EXPECT_NEAR(tut.p.z, kBaselineM * kFocalPx / (kBaselineM * kFocalPx / p.z - e), 1e-9 * p.z);
    // Within 5° of the right camera's axis xR is off by at most 0.33 px (α = −8°): within 1 % to 1 m.
    if (std::abs(alpha + phi) < 5.0 * kDeg && p.z < 1.0) {
      EXPECT_NEAR(tut.p.z / p.z, 1.0, 0.01) << p;
    }
  }
}

TEST(Triangulation, TurnAboutXAndRollAreRectifiedFirst) {
  for (const auto& [pitch, roll] : {std::pair{2.0, 0.0}, {0.0, 3.0}, {-1.5, 2.5}}) {
    const cv::Matx33d r = rig_rotation(1.0 * kDeg, pitch * kDeg, roll * kDeg);
    const RectifiedRig general(rig(r));
    Rng rng(3);
    for (int i = 0; i < 100; ++i) {
      const cv::Point3d p = random_point(rng);
      const ImagePoint left = seen(p, cv::Matx33d::eye(), {0, 0, 0}), right = seen(p, r, {kBaselineM, 0, 0});
      // Derotated, the right point lies on the left point's row: the pair is parallel.
      EXPECT_NEAR(derotate_right(right, r, kFocalPx).p.y, left.y, 1e-9 * std::abs(left.y) + 1e-9);
      expect_point(triangulate_rotated(left, right, r, kBaselineM, kFocalPx), p, 1e-9 * p.z);
      expect_opencv_agrees(general, left, right, p);
    }
  }
}

TEST(Triangulation, DegenerateGeometryIsUnrangedNeverANumber) {
  EXPECT_FALSE(triangulate_parallel({10, 0}, 10, kBaselineM, kFocalPx).ranged);   // zero disparity
  EXPECT_FALSE(triangulate_parallel({10, 0}, 12, kBaselineM, kFocalPx).ranged);   // negative
  EXPECT_FALSE(triangulate_parallel({NAN, 0}, 0, kBaselineM, kFocalPx).ranged);
  EXPECT_FALSE(triangulate_parallel({10, 0}, 0, 0.0, kFocalPx).ranged);            // no baseline
  EXPECT_STREQ(triangulate_parallel({10, 0}, 10, kBaselineM, kFocalPx).why,
               "zero or negative disparity (at infinity or behind the cameras)");
  // A point behind both cameras projects with a negative disparity.
  const cv::Point3d behind(0.1, 0.0, -1.0);
  const ImagePoint l = seen(behind, cv::Matx33d::eye(), {0, 0, 0});
  const ImagePoint r = seen(behind, cv::Matx33d::eye(), {kBaselineM, 0, 0});
  EXPECT_FALSE(triangulate_parallel(l, r.x, kBaselineM, kFocalPx).ranged);
  // Verged: beyond the fixation term the denominator turns negative.
  const double phi = 3.0 * kDeg;
  EXPECT_FALSE(triangulate_verged({0, 0}, kFocalPx * std::tan(phi) + 1.0, kBaselineM, kFocalPx, phi).ranged);
  const RectifiedRig general(rig(cv::Matx33d::eye()));
  EXPECT_FALSE(general.triangulate({300, 200}, {300, 200}).ranged);
  EXPECT_FALSE(general.triangulate_opencv({300, 200}, {310, 200}).ranged);  // right of the left: behind
}

TEST(Triangulation, DepthSigmaFollowsTheDisparitys) {
  // σZ = Z²·σd / (b·f): at 1 m, 0.1 px of disparity is 3.0 mm.
  EXPECT_NEAR(depth_sigma_m(1.0, 0.1, kBaselineM, kFocalPx), 0.1 / (kBaselineM * kFocalPx), 1e-15);
  EXPECT_NEAR(depth_sigma_m(1.0, 0.1, kBaselineM, kFocalPx), 0.003007, 1e-6);
}

TEST(RectifiedRig, RawAndRectifiedPointsRoundTripThroughALens) {
  StereoCalibration c = rig(rig_rotation(0.5 * kDeg, 0.2 * kDeg, 0.3 * kDeg));
  c.d_left = {-0.2, 0.05, 0.0, 0.0, 0.0};
  c.d_right = {-0.18, 0.04, 0.001, 0.0, 0.0};
  const RectifiedRig r(c);
  for (const Side s : {Side::Left, Side::Right})
    for (const cv::Point2d raw : {cv::Point2d(100, 80), {320, 240}, {600, 400}}) {
      const cv::Point2d back = r.raw_of_rectified(s, r.rectify_raw(s, raw));
      EXPECT_NEAR(back.x, raw.x, 1e-3);
      EXPECT_NEAR(back.y, raw.y, 1e-3);
    }
}

}  // namespace
}  // namespace robocop::stereo
