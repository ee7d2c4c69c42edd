// Pictures of a printed chessboard as the robot's camera takes them, for
// calibrating it (vision/camera_calibration.h) against a lens whose
// intrinsics and distortion are known: the tests recover them.
//
// Model. A flat board of (cols + 1) × (rows + 1) squares — `cols` × `rows`
// inner corners, OpenCV's count — on a white margin, in front of a grey
// background, seen through the camera's lens (robot/lens.h, the renderer's
// model: each ray is the one the lens brings to that point of the sensor).
// The board stands `distance_m` ahead of the camera, its centre shifted
// right/down by offset_x/y_m, turned by yaw (about the camera's vertical),
// pitch (about its horizontal) and roll (about its axis), in that order.
// Each pixel is the mean of kChessboardSubsamples² point samples over its
// area (anti-aliased edges, so corners can be found to a fraction of a
// pixel); the rays of the samples are interpolated between the rays of the
// pixel grid's corners, which the lens gives exactly. No noise, no lighting:
// levels are the white, black and background ones below.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/description.h"

namespace robocop::sim {

inline constexpr int kChessboardSubsamples = 4;  // per pixel side: 16 samples, a 1/16-level step at an edge

struct ChessboardScene {
  int cols = 9, rows = 6;        // inner corners
  double square_m = 0.025;       // side of a square
  double margin_squares = 1.0;   // white margin around the squares [squares]
  double white = 230.0, black = 25.0, background = 90.0;  // [8-bit levels]
};

struct ChessboardView {
  double distance_m = 0.5;       // board centre ahead of the camera
  double offset_x_m = 0.0;       // board centre right of the optical axis
  double offset_y_m = 0.0;       // board centre below the optical axis
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
};

// Renders the board into `bgr` (CV_8UC3 of the camera's size). Throws
// std::invalid_argument for a lens that folds inside the image.
void render_chessboard(const robot::CameraParams& camera, const ChessboardScene& scene, const ChessboardView& view,
                       cv::Mat& bgr);

// Where the board's inner corner (c, r) appears [px, continuous
// coordinates: pixel u spans [u, u + 1)]; nullopt behind the camera.
std::optional<cv::Point2d> chessboard_corner_px(const robot::CameraParams& camera, const ChessboardScene& scene,
                                                const ChessboardView& view, int c, int r);

// `count` views spread over the field, the whole board with its margin at
// least `border_px` inside the image in each: a random distance, offset and
// turn, drawn from `seed`, tried until they fit.
std::vector<ChessboardView> calibration_views(const robot::CameraParams& camera, const ChessboardScene& scene,
                                              int count, std::uint64_t seed, double border_px = 8.0);

// The same board as the right eye of a parallel stereo pair sees it, the eye
// `baseline_m` to the right of the camera that sees `left_view`, turned as it.
ChessboardView right_eye_view(const ChessboardView& left_view, double baseline_m);
// `count` views (as calibration_views draws them) whose board fits both eyes.
std::vector<ChessboardView> stereo_calibration_views(const robot::CameraParams& camera, const ChessboardScene& scene,
                                                     int count, std::uint64_t seed, double baseline_m,
                                                     double border_px = 8.0);

}  // namespace robocop::sim
