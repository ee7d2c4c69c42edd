// Reading images at the edge, with the checks the CLI needs.
//
// load_bgr_image() reads a file with cv::IMREAD_UNCHANGED and accepts only
// 8-bit, 3-channel images; anything else — a missing or unreadable file, an
// undecodable or empty image, another channel count or depth — is an
// InputError naming the file and what was found versus expected. No silent
// conversion: a grey or 16-bit image is rejected, not reinterpreted.
// load_grey_or_bgr_image() also accepts 8-bit single-channel images. A JPEG
// without its end-of-image marker, a PNG with a chunk cut short, a wrong CRC
// or no IEND chunk (truncated or corrupt files, which decoders turn into grey
// pictures with a warning), and a file over 64 MiB are InputErrors too.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace robocop::vision {

cv::Mat load_bgr_image(const std::string& path);
cv::Mat load_grey_or_bgr_image(const std::string& path);
// Checks an in-memory frame the same way; `what` names it in the message.
void check_bgr_image(const cv::Mat& image, const std::string& what);
// Writes an image whole or not at all (encoded in memory, then written
// atomically): InputError when the extension is unknown, std::runtime_error
// naming the file when writing fails (the old file, if any, stays).
void save_image(const cv::Mat& image, const std::string& path);

}  // namespace robocop::vision
