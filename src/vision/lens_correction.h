// Undoing the lens's distortion (robot/lens.h) for vision, the two ways
// vision::Perception offers (perception.h, PerceptionOptions::lens):
//  * the image: an undistortion map made once per camera (OpenCV's
//    initUndistortRectifyMap), then one pass per frame into an image with the
//    lens's own intrinsics and no distortion, each pixel copied from the
//    frame's pixel nearest to where the lens put it: no colour is made that
//    the camera did not see, which bilinear blends at every edge do. The map
//    is a table of source offsets, so a frame costs one gather of 3 bytes a
//    pixel and no allocation (cv::remap's nearest path took 3× as long);
//  * the points: a blob's box measured through the lens — the pixels that
//    make its extremes (the middle of its top row's and bottom row's pixels,
//    the middle of the rows reaching its left and right columns) and its
//    centroid, each undistorted.
// Both keep to the camera model's continuous coordinates (pixel u spans
// [u, u + 1)); OpenCV's matrices put pixel centres at whole numbers
// (opencv_camera_matrix()).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "robot/lens.h"
#include "vision/blobs.h"
#include "vision/targets.h"

namespace robocop::vision {

// The 3×3 camera matrix of `lens` in OpenCV's convention (CV_64F).
cv::Mat opencv_camera_matrix(const robot::Lens& lens);
// `lens`'s five coefficients as a 1×5 CV_64F row.
cv::Mat opencv_distortion(const robot::Lens& lens);

// For each pixel of the undistorted image (raster order), the frame's pixel
// nearest to where the lens put it (y · width + x), or -1 outside the frame.
std::vector<std::int32_t> make_undistort_map(const robot::Lens& lens);
// Undistorts `image` (the frame, or any 8-bit image of its pixels, such as
// labels) into `out` through the map (reallocated only when its size or
// type differs); what the lens did not see is 0.
void undistort_frame(const cv::Mat& image, const std::vector<std::int32_t>& map, cv::Mat& out);

// The blob's box and centroid as the ideal pinhole sees them (see above),
// from its runs (raster order); a point that does not undistort keeps its
// pixel coordinates.
MeasuredBox undistorted_box(const Blob& blob, std::span<const Run> runs, const robot::Lens& lens);

}  // namespace robocop::vision
