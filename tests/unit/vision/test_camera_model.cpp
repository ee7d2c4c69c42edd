// The pinhole model's inverses agree with its forward projection.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "vision/camera_model.h"

using namespace robocop::vision;

TEST(CameraModel, FloorAndHeightDistancesInvertProjection) {
  CameraModel cam;
  EXPECT_NEAR(cam.focal_px(), 320.0 / std::tan(30.0 * std::numbers::pi / 180.0), 1e-9);
  for (double d : {0.3, 0.5, 1.0, 2.0, 3.5}) {
    const auto bottom = cam.row_of(d, 0.0);
    ASSERT_TRUE(bottom);
    EXPECT_NEAR(*cam.distance_from_floor(*bottom), d, 1e-9 * d);
    const double h = *bottom - *cam.row_of(d, cam.target_height_m);
    EXPECT_NEAR(cam.height_rows_at(d), h, 1e-9);
    EXPECT_NEAR(*cam.distance_from_height(h), d, 1e-6 * d);
    EXPECT_NEAR(*cam.distance_from_top(*cam.row_of(d, cam.target_height_m)), d, 1e-9 * d);
  }
  // Farther targets' tops sit lower in the image; a row at the far-rim limit has no distance.
  EXPECT_LT(*cam.distance_from_top(40.0), *cam.distance_from_top(60.0));
  EXPECT_FALSE(cam.distance_from_top(*cam.row_of(1e6, cam.target_height_m) + 1.0));
  // The horizon row (tilt 15° above the centre) has no floor distance.
  EXPECT_FALSE(cam.distance_from_floor(cam.cy() - cam.focal_px() * std::tan(15.0 * std::numbers::pi / 180.0) - 1.0));
  EXPECT_NEAR(cam.bearing(cam.cx()), 0.0, 1e-12);
  EXPECT_GT(cam.bearing(0.0), 0.0);  // left is positive
}

TEST(CameraModel, WidthShrinksWithDistance) {
  CameraModel cam;
  // At 1 m to the axis (0.95 near), the 0.10 m cylinder spans about f·0.1/depth.
  const double w = cam.width_rows_at(0.95);
  EXPECT_NEAR(w, cam.focal_px() * 0.1 / (1.0 * std::cos(0.2617993877991494) + 0.025 * std::sin(0.2617993877991494)), 1e-9);
  EXPECT_GT(cam.width_rows_at(0.5), cam.width_rows_at(1.0));
}

TEST(CameraModel, UprightColumnsFollowLeaningVerticals) {
  CameraModel cam;
  const double f = cam.focal_px(), th = 15.0 * std::numbers::pi / 180.0;
  // Pinhole projection of a world point `d` ahead, `l` to the left, `z` up.
  auto project = [&](double d, double l, double z) {
    const double zc = d * std::cos(th) - (z - cam.height_m) * std::sin(th);
    const double yc = -d * std::sin(th) - (z - cam.height_m) * std::cos(th);
    return std::pair{cam.cx() - f * l / zc, cam.cy() + f * yc / zc};
  };
  for (double d : {0.4, 1.0, 2.5})
    for (double l : {-0.6, -0.1, 0.3, 0.8}) {
      const auto [u0, v0] = project(d, l, 0.0);
      const auto [u1, v1] = project(d, l, 0.25);
      if (std::abs(l) > 0.2) {
        EXPECT_GT(std::abs(u1 - u0), 1.0) << "a vertical off the axis leans";
      }
      // The vertical's top maps onto its foot's column, and back.
      EXPECT_NEAR(cam.upright_x(u1, v1, v0), u0, 1e-6);
      EXPECT_NEAR(cam.column_on_row(u0, v1, v0), u1, 1e-6);
    }
  CameraModel level = cam;
  level.tilt_deg = 0.0;
  EXPECT_DOUBLE_EQ(level.upright_x(100.0, 10.0, 400.0), 100.0);
}

TEST(CameraModel, BoxWidthMatchesTheSilhouetteOffAxis) {
  // The silhouette of an upright cylinder is bounded by the two sight lines
  // tangent to it; at mid-height their pinhole columns are the width the
  // model must predict, from the centre to the image's edge. (Off the axis a
  // cylinder at one forward distance is farther away but seen on a stretched
  // part of the image: the net growth is √(1 + tan² bearing), not 1 + u².)
  CameraModel cam;
  const double f = cam.focal_px(), th = 15.0 * std::numbers::pi / 180.0;
  const double r = cam.target_diameter_m / 2.0, z = cam.target_height_m / 2.0;
  auto column = [&](double ahead, double left) {
    const double zc = ahead * std::cos(th) - (z - cam.height_m) * std::sin(th);
    return cam.cx() - f * left / zc;
  };
  for (double near : {0.5, 1.0, 2.8})
    for (double bearing_deg : {0.0, 10.0, 20.0, 28.0}) {
      const double axis = near + r, left = axis * std::tan(bearing_deg * std::numbers::pi / 180.0);
      const double range = std::hypot(axis, left), centre = std::atan2(left, axis), half = std::asin(r / range);
      const double tangent = std::sqrt(range * range - r * r);
      const double x0 = column(tangent * std::cos(centre + half), tangent * std::sin(centre + half));
      const double x1 = column(tangent * std::cos(centre - half), tangent * std::sin(centre - half));
      const double width = x1 - x0;
      EXPECT_NEAR(cam.box_width_at(near, (x0 + x1) / 2.0, 0.0), width, 0.01 * width)
          << "near " << near << " m, bearing " << bearing_deg << " deg";
    }
}
