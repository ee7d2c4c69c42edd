// The tutorial's edge detector.
//
// A pixel is an edge (255) when the lightest and the darkest of its neighbours
// differ by more than `threshold`, otherwise 0. Two neighbourhoods:
//  * Ring8 — the tutorial's wording: the 8 pixels around it, not itself.
//  * Square3x3 — the 3×3 square including the pixel, i.e. the 3×3
//    morphological gradient (dilate − erode) thresholded; tests check it equals
//    cv::morphologyEx(MORPH_GRADIENT) > threshold exactly.
// Pixels outside the image are ignored (as OpenCV's morphology does by
// default), so border pixels use their in-image neighbours only. Input is one
// 8-bit channel (edges_bgr() converts BGR to grey first). Row-pointer loops,
// no allocation when `out` already has the right size and type.
#pragma once

#include <opencv2/core.hpp>

namespace robocop::vision {

enum class EdgeNeighbourhood { Ring8, Square3x3 };

void detect_edges(const cv::Mat& grey, int threshold, cv::Mat& out,
                  EdgeNeighbourhood hood = EdgeNeighbourhood::Ring8);

// BGR (CV_8UC3) → grey (cv::COLOR_BGR2GRAY) → detect_edges().
void edges_bgr(const cv::Mat& bgr, int threshold, cv::Mat& grey_scratch, cv::Mat& out,
               EdgeNeighbourhood hood = EdgeNeighbourhood::Ring8);

}  // namespace robocop::vision
