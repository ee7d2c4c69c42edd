// The camera: pinhole geometry to the pixel, darkness, and the headlight.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "sim/camera_renderer.h"
#include "sim_fixtures.h"

namespace robocop::sim {
namespace {

using testing::empty_room;
using testing::room_centre;

// Leftmost and rightmost labelled column in row v, and the topmost labelled row
// in column u.
struct Extent {
  int left = -1, right = -1;
};
Extent row_extent(const cv::Mat& labels, int v, int label) {
  Extent e;
  for (int u = 0; u < labels.cols; ++u)
    if (labels.at<std::uint8_t>(v, u) == label) {
      if (e.left < 0) e.left = u;
      e.right = u;
    }
  return e;
}
int top_row(const cv::Mat& labels, int u, int label) {
  for (int v = 0; v < labels.rows; ++v)
    if (labels.at<std::uint8_t>(v, u) == label) return v;
  return -1;
}

// Image size, target distance and offset, and a webcam-like lens (given
// intrinsics, barrel and decentring distortion) or the default pinhole.
class RendererGeometry : public ::testing::TestWithParam<std::tuple<int, int, double, double, bool>> {};

TEST_P(RendererGeometry, CylinderAppearsWherePinholeMathsPutsIt) {
  const auto [w, h, dist, side, lens] = GetParam();
  Arena a = empty_room();
  a.robot.camera.width_px = w;
  a.robot.camera.height_px = h;
  if (lens) {
    robot::CameraParams& c = a.robot.camera;
    c.fx_px = 0.85 * w;
    c.fy_px = 0.86 * w;
    c.cx_px = 0.51 * w;
    c.cy_px = 0.48 * h;
    c.k1 = -0.25;
    c.k2 = 0.08;
    c.p1 = 0.001;
  }
  const World world(a);
  const Vec2 c = room_centre(a);
  const Pose pose{c.x - 0.7, c.y, 0.1};
  const Vec2 f = unit(pose.theta_rad), l{-f.y, f.x};
  const Vec2 eye = Vec2{pose.x_m, pose.y_m} + f * a.robot.camera.forward_m;
  const Vec2 centre = eye + f * dist + l * side;
  std::vector<TargetInstance> targets{{centre, TargetKind::Criminal, false}};
  CameraRenderer cam(world, a.robot.camera);
  Rng rng(1);
  cv::Mat bgr, labels;
  cam.render(pose, targets, rng, bgr, &labels);

  // Silhouette edges: the tangent points of the base circle seen from the eye,
  // at half the cylinder's height. Their pixel columns bound the label.
  const double r = a.target_diameter_m / 2, d = norm(centre - eye);
  const double half = std::asin(r / d), az = std::atan2(dot(centre - eye, l), dot(centre - eye, f));
  const double tangent_len = std::sqrt(d * d - r * r);
  const auto tangent = [&](double sign) {
    const double ang = pose.theta_rad + az + sign * half;
    return eye + unit(ang) * tangent_len;
  };
  const Vec2 tl = tangent(+1), tr = tangent(-1);
  const auto pl = cam.project(pose, tl.x, tl.y, a.target_height_m / 2);
  const auto pr = cam.project(pose, tr.x, tr.y, a.target_height_m / 2);
  ASSERT_TRUE(pl && pr);
  const int row = static_cast<int>(std::floor((pl->y + pr->y) / 2));
  const Extent e = row_extent(labels, row, 1);
  ASSERT_GE(e.left, 0) << "cylinder not rendered";
  // Pixel u covers [u, u+1): the edge pixel's left side is within 1 px of the projection.
  EXPECT_NEAR(e.left, pl->x, 1.0);
  EXPECT_NEAR(e.right + 1, pr->x, 1.0);
  // Top: the front of the rim at the top, straight in front of the eye.
  const Vec2 front = centre - (centre - eye) * (r / d);
  const auto pt = cam.project(pose, front.x, front.y, a.target_height_m);
  ASSERT_TRUE(pt);
  if (pt->y >= 0) {  // close cylinders rise out of the picture
    const int top = top_row(labels, static_cast<int>(pt->x), 1);
    EXPECT_NEAR(top, pt->y, 1.0);
  }
  // And the bottom of the silhouette stands on the floor where the front of the base projects.
  const auto pb = cam.project(pose, front.x, front.y, 0.0);
  int bottom = -1;
  for (int v = labels.rows - 1; v >= 0 && pb && pb->y < labels.rows; --v)
    if (labels.at<std::uint8_t>(v, static_cast<int>(pt->x)) == 1) { bottom = v; break; }
  if (pb && pb->y < labels.rows) {
    EXPECT_NEAR(bottom + 1, pb->y, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Poses, RendererGeometry,
                         ::testing::Values(std::make_tuple(320, 240, 0.8, 0.0, false),
                                           std::make_tuple(320, 240, 1.2, 0.25, false),
                                           std::make_tuple(320, 240, 0.6, -0.2, false),
                                           std::make_tuple(640, 480, 1.0, 0.1, false),
                                           std::make_tuple(640, 480, 0.5, -0.15, false),
                                           std::make_tuple(640, 480, 1.5, -0.3, false),
                                           std::make_tuple(320, 240, 0.8, 0.3, true),
                                           std::make_tuple(640, 480, 0.6, -0.25, true),
                                           std::make_tuple(640, 480, 1.2, 0.4, true)));

double mean_level(Arena a, double ambient) {
  a.lighting.ambient = ambient;
  a.lighting.read_noise_dn = 2.0;
  a.lighting.shot_noise_gain = 0.6;
  const World world(a);
  const Vec2 c = room_centre(a);
  std::vector<TargetInstance> none;
  CameraRenderer cam(world, a.robot.camera);
  Rng rng(5);
  cv::Mat bgr;
  cam.render({c.x - 0.5, c.y, 0.3}, none, rng, bgr);
  const cv::Scalar m = cv::mean(bgr);
  return (m[0] + m[1] + m[2]) / 3;
}

TEST(RendererLight, MeanBrightnessFallsAsAmbientFalls) {
  const Arena a = empty_room();
  double previous = 1e9;
  for (double ambient : {1.0, 0.6, 0.3, 0.1, 0.0}) {
    const double m = mean_level(a, ambient);
    EXPECT_LT(m, previous) << "ambient " << ambient;
    previous = m;
  }
}

TEST(RendererLight, AtAmbientZeroOnlyTheHeadlightLights) {
  Arena a = empty_room();
  a.lighting.ambient = 0.0;
  a.lighting.headlight_intensity = 0.0;
  const World world(a);
  const Vec2 c = room_centre(a);
  std::vector<TargetInstance> t{{{c.x + 0.3, c.y}, TargetKind::Criminal, false}};
  CameraRenderer cam(world, a.robot.camera);
  Rng rng(5);
  cv::Mat bgr;
  cam.render({c.x - 0.5, c.y, 0.0}, t, rng, bgr);
  EXPECT_EQ(cv::countNonZero(bgr.reshape(1)), 0);  // pitch dark, no noise: black
  a.lighting.headlight_intensity = 0.6;
  const World lit_world(a);
  CameraRenderer lit(lit_world, a.robot.camera);
  lit.render({c.x - 0.5, c.y, 0.0}, t, rng, bgr);
  // The headlight cone lights the middle of the picture, not its corners.
  const int horizon = static_cast<int>(a.robot.camera.height_px / 2 - lit.focal_px() * std::tan(a.robot.camera.tilt_deg * M_PI / 180));
  EXPECT_GT(bgr.at<cv::Vec3b>(horizon, bgr.cols / 2)[2], 40);  // the criminal, lit
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
}

TEST(RendererLight, HeadlightFallsOffWithTheInverseSquare) {
  // Facing the east wall at ambient 0 without noise, the wall pixel on the
  // horizon row (a horizontal ray, 15 degrees off the camera axis, well inside
  // the full cone) reads 255 * albedo * I * cos / t^2: doubling the distance
  // quarters the level.
  Arena a = empty_room();
  a.lighting.ambient = 0.0;
  const World world(a);
  const double east = a.rooms[0].origin_m.x + a.rooms[0].size_m.x;
  // A height on the east wall with no door in front of it.
  const Room& room = a.rooms[0];
  double y = 0;
  for (double offset : {0.3, 0.75, 1.2}) {
    bool clear = true;
    for (const Door* d : {&room.entrance, &room.exit})
      if (d->wall == WallSide::East && std::fabs(d->offset_m - offset) < d->width_m / 2 + a.door_frame_m + 0.1) clear = false;
    if (clear) { y = room.origin_m.y + offset; break; }
  }
  ASSERT_NE(y, 0);
  CameraRenderer cam(world, a.robot.camera);
  const int horizon = static_cast<int>(a.robot.camera.height_px / 2 - cam.focal_px() * std::tan(a.robot.camera.tilt_deg * M_PI / 180));
  std::vector<TargetInstance> none;
  Rng rng(1);
  cv::Mat bgr;
  const auto level_at = [&](double t) {
    cam.render({east - t - a.robot.camera.forward_m, y, 0.0}, none, rng, bgr);
    return static_cast<double>(bgr.at<cv::Vec3b>(horizon, a.robot.camera.width_px / 2)[1]);
  };
  const double near = level_at(0.8), far = level_at(1.6);
  const double expected_near = 255 * world.materials().wall[1] * a.lighting.headlight_intensity / (0.8 * 0.8);
  EXPECT_NEAR(near, expected_near, 0.02 * expected_near + 1);
  EXPECT_NEAR(near / far, 4.0, 0.15);
}

TEST(RendererLight, NoiseIsSeededAndRenderingAllocatesOnce) {
  const Arena a = empty_room();
  const World world(a);
  CameraRenderer cam(world, a.robot.camera);
  const Vec2 c = room_centre(a);
  std::vector<TargetInstance> none;
  Rng r1(9), r2(9);
  cv::Mat f1, f2;
  cam.render({c.x, c.y, 0.2}, none, r1, f1);
  const uchar* data = f1.data;
  cam.render({c.x, c.y, 0.2}, none, r2, f2);
  EXPECT_EQ(cv::norm(f1, f2, cv::NORM_INF), 0.0);
  cam.render({c.x, c.y, 0.2}, none, r1, f1);
  EXPECT_EQ(f1.data, data);  // the frame buffer is reused
}

TEST(RendererLight, DoorFramesHaveTheirOwnColour) {
  // Looking at the exit door from inside: the frame beside the opening is blue
  // (B > R), the wall grey (B ~ R).
  Arena a = empty_room();
  a.lighting.ambient = 1.0;
  const World world(a);
  const Room& room = a.rooms[0];
  const Vec2 door = door_centre(room, room.exit), n = inward_normal(room.exit.wall);
  const Vec2 along{-n.y, n.x};
  const Vec2 eye_target = door + along * (room.exit.width_m / 2 + a.door_frame_m / 2);
  const Vec2 at = door + n * 0.8;
  const double heading = std::atan2(eye_target.y - at.y, eye_target.x - at.x);
  CameraRenderer cam(world, a.robot.camera);
  std::vector<TargetInstance> none;
  Rng rng(1);
  cv::Mat bgr;
  const Pose pose{at.x - std::cos(heading) * a.robot.camera.forward_m, at.y - std::sin(heading) * a.robot.camera.forward_m, heading};
  cam.render(pose, none, rng, bgr);
  const auto p = cam.project(pose, eye_target.x, eye_target.y, 0.2);
  ASSERT_TRUE(p);
  const cv::Vec3b px = bgr.at<cv::Vec3b>(static_cast<int>(p->y), static_cast<int>(p->x));
  EXPECT_GT(px[0], px[2] + 60) << px;
}

}  // namespace
}  // namespace robocop::sim
