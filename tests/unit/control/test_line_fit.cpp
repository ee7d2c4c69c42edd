// FitLineFollower: inverse perspective and the fit on masks drawn by projecting
// a known floor line through the camera model, on a rendered simulator frame,
// and the follower's steering signs and line-lost behaviour.
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/line_fit.h"
#include "line_drive.h"
#include "sim/arena_generator.h"
#include "sim/simulation.h"
#include "vision/perception.h"

namespace {

using namespace robocop;
using control::FitLineParams;
using control::FloorPoint;

FitLineParams params_320() {
  FitLineParams p;
  p.camera.width_px = 320;
  p.camera.height_px = 240;
  p.camera_forward_m = 0.08;
  return p;
}

// Paints the floor band |L − lateral(X)| ≤ width/2 (X forward of the axle) by
// inverting each pixel's floor point, the way the renderer sees the floor.
template <typename F>
cv::Mat draw_floor_line(const FitLineParams& p, F lateral, double width_m = 0.025) {
  cv::Mat m(p.camera.height_px, p.camera.width_px, CV_8UC1, cv::Scalar(0));
  const double t = p.camera.tilt_deg * std::numbers::pi / 180.0;
  for (int y = 0; y < m.rows; ++y) {
    const auto d = p.camera.distance_from_floor(y + 0.5);
    if (!d) continue;
    const double depth = *d * std::cos(t) + p.camera.height_m * std::sin(t);
    std::uint8_t* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) {
      const double l = std::tan(p.camera.bearing(x + 0.5)) * depth;
      if (std::abs(l - lateral(p.camera_forward_m + *d)) <= width_m / 2) row[x] = 255;
    }
  }
  return m;
}

TEST(LineFit, RecoversAStraightFloorLine) {
  const FitLineParams p = params_320();
  // L = 0.04 + 0.2·X: 4 cm left at the axle, heading atan(0.2) = 11.3° left.
  const cv::Mat m = draw_floor_line(p, [](double x) { return 0.04 + 0.2 * x; });
  std::vector<FloorPoint> pts;
  const auto f = control::fit_floor_line(m, p, std::nullopt, pts);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->a_m, 0.04, 0.004);
  EXPECT_NEAR(f->b, 0.2, 0.01);
  EXPECT_NEAR(f->offset_m, 0.04 + 0.2 * p.lookahead_m, 0.004);
  EXPECT_NEAR(f->heading_rad, std::atan(0.2), 0.01);
  EXPECT_GE(f->points, 20);
  EXPECT_NEAR(f->near_m, 0.08 + 0.19, 0.02);  // bottom row of a 15° tilted camera 0.15 m up
}

TEST(LineFit, RightOfTheRobotIsNegative) {
  const FitLineParams p = params_320();
  const cv::Mat m = draw_floor_line(p, [](double) { return -0.05; });
  std::vector<FloorPoint> pts;
  const auto f = control::fit_floor_line(m, p, std::nullopt, pts);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->offset_m, -0.05, 0.004);
  EXPECT_NEAR(f->heading_rad, 0.0, 0.01);
}

TEST(LineFit, CurveUsesTheNearPortion) {
  FitLineParams p = params_320();
  // Straight ahead up to X = 0.40 m, then bending left at 45°.
  const cv::Mat m = draw_floor_line(p, [](double x) { return x < 0.40 ? 0.0 : (x - 0.40); });
  std::vector<FloorPoint> pts;
  p.fit_span_m = 0.10;  // the near 10 cm: all before the bend
  const auto near = control::fit_floor_line(m, p, std::nullopt, pts);
  ASSERT_TRUE(near.has_value());
  EXPECT_NEAR(near->heading_rad, 0.0, 0.03);
  p.fit_span_m = 0.60;  // takes in the bend: heading turns left
  const auto wide = control::fit_floor_line(m, p, std::nullopt, pts);
  ASSERT_TRUE(wide.has_value());
  EXPECT_GT(wide->heading_rad, 0.15);
}

TEST(LineFit, DistractorBesideTheLineIsNotJoined) {
  const FitLineParams p = params_320();
  cv::Mat m = draw_floor_line(p, [](double) { return 0.0; });
  cv::rectangle(m, cv::Rect(250, 150, 40, 30), cv::Scalar(255), cv::FILLED);  // a door-frame-like patch
  std::vector<FloorPoint> pts;
  const auto f = control::fit_floor_line(m, p, std::nullopt, pts);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(f->offset_m, 0.0, 0.004);
  EXPECT_NEAR(f->heading_rad, 0.0, 0.01);
}

TEST(LineFit, EmptyMaskHasNoFitAndWrongSizeThrows) {
  const FitLineParams p = params_320();
  std::vector<FloorPoint> pts;
  EXPECT_FALSE(control::fit_floor_line(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), p, std::nullopt, pts).has_value());
  EXPECT_THROW(control::fit_floor_line(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), p, std::nullopt, pts),
               std::invalid_argument);
  EXPECT_THROW(control::fit_floor_line(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)), p, std::nullopt, pts),
               std::invalid_argument);
}

TEST(LineFitFollower, TurnsTowardTheLineAndHoldsThenLoses) {
  const FitLineParams p = params_320();
  control::FitLineFollower f(p);
  const cv::Mat left = draw_floor_line(p, [](double) { return 0.06; });
  const cv::Mat right = draw_floor_line(p, [](double) { return -0.06; });
  const cv::Mat none(240, 320, CV_8UC1, cv::Scalar(0));
  control::LineInput in;
  in.line_mask = &left;
  in.time_s = 0.0;
  control::Steer s = f.update(in);
  EXPECT_TRUE(s.line_seen);
  EXPECT_GT(s.turn, 0.1);
  EXPECT_NEAR(s.error, 0.06, 0.005);
  f.reset();
  in.line_mask = &right;
  s = f.update(in);
  EXPECT_LT(s.turn, -0.1);
  const double turn = s.turn;
  // Lost: the last steer is kept for hold_s, then line_seen = false, backing up
  // while turning toward the last turn's side (right).
  in.line_mask = &none;
  in.time_s = p.hold_s * 0.5;
  s = f.update(in);
  EXPECT_TRUE(s.line_seen);
  EXPECT_DOUBLE_EQ(s.turn, turn);
  in.time_s = p.hold_s + 0.1;
  s = f.update(in);
  EXPECT_FALSE(s.line_seen);
  EXPECT_DOUBLE_EQ(s.forward, -p.lost_reverse);
  EXPECT_LT(s.turn, 0.0);
}

TEST(LineFitFollower, SlowsDownOnLargeHeadingError) {
  const FitLineParams p = params_320();
  const cv::Mat straight = draw_floor_line(p, [](double) { return 0.0; });
  // Crossing the robot's path at the look-ahead point, 31° to the left: no
  // offset there, so the turn comes from the heading term alone.
  const double la = p.lookahead_m;
  const cv::Mat skew = draw_floor_line(p, [la](double x) { return 0.6 * (x - la); });
  control::FitLineFollower a(p), b(p);
  control::LineInput in;
  in.line_mask = &straight;
  const double fwd_straight = a.update(in).forward;
  in.line_mask = &skew;
  const control::Steer s = b.update(in);
  EXPECT_NEAR(fwd_straight, 1.0, 0.02);
  EXPECT_LT(s.forward, 0.7);
  EXPECT_GT(s.turn, 0.0);
}

TEST(LineFit, RenderedStartFrameSeesTheLineAhead) {
  // The default arena's start pose is on the line just inside the entrance;
  // the line bends sharply right 0.2 m ahead, under the camera's near edge. The fit on vision's Line mask of
  // the rendered frame must lie on the true line (the dense line taken into the
  // robot frame) where it sees it: within 2 cm at the fit's near end.
  for (double ambient : {0.0, 0.1, 1.0}) {
    sim::Arena arena = std::getenv("LINE_DEBUG_SEED") ? sim::generate_arena(std::strtoull(std::getenv("LINE_DEBUG_SEED"), nullptr, 10)) : sim::default_arena();
    arena.lighting.ambient = ambient;
    sim::Simulation sim(arena);
    sim::CameraRenderer eye(sim.world(), arena.robot.camera);
    Rng rng(3);
    cv::Mat frame;
    eye.render(sim.pose(), sim.targets(), rng, frame);
    vision::Perception perception(vision::default_colours(), vision::camera_model_of(sim::robot_as_run(arena)));
    perception.process(frame);
    cv::Mat mask;
    perception.mask(vision::ColourClass::Line, mask);
    if (std::getenv("LINE_DEBUG_DUMP")) {  // for eyes: the frame and its line mask
      cv::imwrite("/tmp/line_frame_" + std::to_string(ambient) + ".png", frame);
      cv::imwrite("/tmp/line_mask_" + std::to_string(ambient) + ".png", mask);
    }
    FitLineParams p = params_320();
    p.camera = vision::camera_model_of(sim::robot_as_run(arena));
    std::vector<FloorPoint> pts;
    const auto f = control::fit_floor_line(mask, p, std::nullopt, pts);
    ASSERT_TRUE(f.has_value()) << "ambient " << ambient << ": " << cv::countNonZero(mask) << " line pixels, "
                               << pts.size() << " tracked";
    const double x0 = f->near_m + 0.02;
    const double predicted = f->a_m + f->b * x0;
    const robot::Pose& pose = sim.pose();
    double best = 1e9;
    for (const Vec2& q : sim.world().line().points) {
      const Vec2 r = rotate(q - Vec2{pose.x_m, pose.y_m}, -pose.theta_rad);  // robot frame
      if (std::abs(r.x - x0) < 0.004) best = std::min(best, std::abs(r.y - predicted));
    }
    EXPECT_LT(best, 0.02) << "ambient " << ambient << ": fit a=" << f->a_m << " b=" << f->b;
  }
}

}  // namespace
