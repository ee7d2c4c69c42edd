// `robocop calibrate`'s window (OpenCV highgui): click a pixel or drag a
// rectangle over a target, press a class's key to assign it, n for the next
// image, +/- for the tolerance, s to save, q to quit; the pixels the current
// colours classify are dotted white, and the separation report is printed
// after each assignment.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "apps/calibrate_support.h"

namespace robocop::cli {

// Throws InputError when there is no display to open the window on.
void require_display();

void run_window(const CalibrateArgs& a, const std::vector<cv::Mat>& images, vision::SampleStat stat);

}  // namespace robocop::cli
