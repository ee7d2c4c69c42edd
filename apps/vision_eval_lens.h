// The lens `robocop vision-eval` renders its frames through (--lens,
// --camera-calib) and how it tells the camera model: the calibration file's
// intrinsics and distortion, with --lens's coefficients in their place when
// both are given. Bad input (a malformed --lens, a calibration of another
// size than the frames, a lens folding inside the image) is an InputError.
#pragma once

#include <optional>
#include <string>

#include "robot/description.h"

namespace robocop::cli {

// "k1[,k2[,p1[,p2[,k3]]]]" (the rest 0) laid over `camera`.
robot::CameraParams with_lens_coefficients(robot::CameraParams camera, const std::string& lens);
// The rendered camera's intrinsics and distortion for frames of width × height;
// nullopt (the arena robot's own) without --lens and --camera-calib.
std::optional<robot::CameraParams> rendered_lens(int width, int height, const std::string& lens,
                                                 const std::string& camera_calib);

}  // namespace robocop::cli
