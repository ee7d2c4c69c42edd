// Outlines: hull from runs, simplification, the rectangle test.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/blobs.h"
#include "vision/shapes.h"

using namespace robocop::vision;

namespace {
Shape shape_of(const cv::Mat& classes, ShapeAnalyser& sa, const ShapeOptions& o = {}) {
  Segmenter seg;
  seg.process_classes(classes, {1, false});
  EXPECT_EQ(seg.blobs().size(), 1u);
  return sa.analyse(seg.blobs()[0], seg.runs_of(seg.blobs()[0]), o);
}
}  // namespace

TEST(Shapes, AxisAlignedRectangleIsExactlyFourCorners) {
  cv::Mat m(60, 80, CV_8UC1, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(10, 5, 20, 45), cv::Scalar(1), -1);
  ShapeAnalyser sa;
  const Shape s = shape_of(m, sa);
  EXPECT_EQ(s.corners, 4);
  EXPECT_TRUE(s.rectangle);
  EXPECT_DOUBLE_EQ(s.hull_area, 20.0 * 45.0);
  EXPECT_DOUBLE_EQ(s.solidity, 1.0);
  EXPECT_NEAR(s.max_angle_error_deg, 0.0, 1e-9);
}

TEST(Shapes, RotatedRectangleIsARectangle) {
  cv::Mat m(200, 200, CV_8UC1, cv::Scalar(0));
  cv::RotatedRect rr({100, 100}, {50, 120}, 25);
  cv::Point2f p[4];
  rr.points(p);
  std::vector<cv::Point> poly(p, p + 4);
  cv::fillConvexPoly(m, poly, cv::Scalar(1));
  ShapeAnalyser sa;
  const Shape s = shape_of(m, sa);
  EXPECT_EQ(s.corners, 4);
  EXPECT_TRUE(s.rectangle);
  EXPECT_LT(s.max_angle_error_deg, 2.0);  // measured 1.46°; margin 0.54°
}

TEST(Shapes, DiscTriangleAndNotchAreNotRectangles) {
  ShapeAnalyser sa;
  cv::Mat disc(100, 100, CV_8UC1, cv::Scalar(0));
  cv::circle(disc, {50, 50}, 40, cv::Scalar(1), -1);
  EXPECT_FALSE(shape_of(disc, sa).rectangle);
  cv::Mat tri(100, 100, CV_8UC1, cv::Scalar(0));
  std::vector<cv::Point> t{{10, 90}, {90, 90}, {50, 10}};
  cv::fillConvexPoly(tri, t, cv::Scalar(1));
  const Shape st = shape_of(tri, sa);
  EXPECT_EQ(st.corners, 3);
  EXPECT_FALSE(st.rectangle);
  // An L: its hull is a pentagon/rectangle but the blob fills little of it.
  cv::Mat ell(100, 100, CV_8UC1, cv::Scalar(0));
  cv::rectangle(ell, cv::Rect(10, 10, 15, 80), cv::Scalar(1), -1);
  cv::rectangle(ell, cv::Rect(10, 75, 80, 15), cv::Scalar(1), -1);
  EXPECT_FALSE(shape_of(ell, sa).rectangle);
}

TEST(Shapes, BarrelWithCurvedEndsStillReadsAsRectangle) {
  // A cylinder seen from slightly above: straight sides, elliptic arcs on top and bottom.
  cv::Mat m(200, 100, CV_8UC1, cv::Scalar(0));
  cv::rectangle(m, cv::Rect(30, 40, 40, 100), cv::Scalar(1), -1);
  cv::ellipse(m, {50, 140}, {20, 5}, 0, 0, 180, cv::Scalar(1), -1);
  cv::ellipse(m, {50, 40}, {20, 4}, 0, 180, 360, cv::Scalar(1), -1);
  ShapeAnalyser sa;
  const Shape s = shape_of(m, sa);
  EXPECT_EQ(s.corners, 4);
  EXPECT_TRUE(s.rectangle);
}
