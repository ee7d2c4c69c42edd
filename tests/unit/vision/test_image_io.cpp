// Images at the edge: every bad input is an InputError, never a crash.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/errors.h"
#include "vision/calibration.h"
#include "vision/image_io.h"

using namespace robocop;
using namespace robocop::vision;

namespace {
std::string tmp(const std::string& name) { return (std::filesystem::temp_directory_path() / ("robocop_vision_" + name)).string(); }
std::string error_of(const std::string& path) {
  try {
    load_bgr_image(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ImageIo, RejectsMissingEmptyCorruptAndWrongKinds) {
  EXPECT_NE(error_of("/nonexistent.png").find("no such image"), std::string::npos);
  EXPECT_NE(error_of("/tmp").find("directory"), std::string::npos);
  { std::ofstream(tmp("empty.png")); }
  EXPECT_NE(error_of(tmp("empty.png")).find("empty"), std::string::npos);
  { std::ofstream(tmp("junk.png")) << "not a png at all"; }
  EXPECT_NE(error_of(tmp("junk.png")).find("cannot decode"), std::string::npos);
  cv::imwrite(tmp("grey.png"), cv::Mat(4, 4, CV_8UC1, cv::Scalar(9)));
  EXPECT_NE(error_of(tmp("grey.png")).find("1 channel(s), expected 3"), std::string::npos);
  cv::imwrite(tmp("rgba.png"), cv::Mat(4, 4, CV_8UC4, cv::Scalar(9, 9, 9, 9)));
  EXPECT_NE(error_of(tmp("rgba.png")).find("4 channel(s)"), std::string::npos);
  cv::imwrite(tmp("deep.png"), cv::Mat(4, 4, CV_16UC3, cv::Scalar(900, 9, 9)));
  EXPECT_NE(error_of(tmp("deep.png")).find("16-bit"), std::string::npos);
  cv::imwrite(tmp("ok.png"), cv::Mat(4, 5, CV_8UC3, cv::Scalar(1, 2, 3)));
  const cv::Mat ok = load_bgr_image(tmp("ok.png"));
  EXPECT_EQ(ok.cols, 5);
  EXPECT_EQ(load_grey_or_bgr_image(tmp("grey.png")).channels(), 1);
  EXPECT_THROW(save_image(ok, tmp("x.unknownext")), InputError);
}

// Decoders turn a cut JPEG into a picture that is grey below the cut, and say
// so only in a warning; every cut and a flipped byte in a PNG must be errors.
TEST(ImageIo, TruncatedOrCorruptFilesAreErrorsNotGreyPictures) {
  cv::Mat img(120, 160, CV_8UC3);
  cv::randu(img, 0, 255);
  for (const std::string ext : {".jpg", ".png"}) {
    const std::string good = tmp("whole" + ext);
    ASSERT_TRUE(cv::imwrite(good, img));
    std::ifstream in(good, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(load_bgr_image(good).size(), img.size());
    for (const double frac : {0.01, 0.1, 0.5, 0.9, 0.999}) {
      const std::string cut = tmp("cut" + ext);
      std::ofstream(cut, std::ios::binary) << bytes.substr(0, static_cast<size_t>(frac * static_cast<double>(bytes.size())));
      try {
        load_bgr_image(cut);
        ADD_FAILURE() << ext << " cut at " << frac << " was decoded";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(cut + ": "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << ext << " " << frac << ": " << e.what();
      }
    }
    std::remove(good.c_str());
  }
  cv::imwrite(tmp("flip.png"), img);
  std::fstream f(tmp("flip.png"), std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(200);
  f.put('\x55');
  f.close();
  EXPECT_THROW(load_bgr_image(tmp("flip.png")), InputError);
}

TEST(Calibration, MeanAndModeOfTheNeighbourhood) {
  cv::Mat img(20, 20, CV_8UC3, cv::Scalar(10, 20, 30));
  img.at<cv::Vec3b>(5, 5) = cv::Vec3b(100, 20, 30);
  const auto mean = sample_at(img, 5, 5, 1, SampleStat::Mean);
  EXPECT_DOUBLE_EQ(mean[0], std::round(100.0 * (8 * 10 + 100) / 9.0) / 100.0);
  EXPECT_DOUBLE_EQ(mean[1], 20.0);
  const auto mode = sample_at(img, 5, 5, 1, SampleStat::Mode);
  EXPECT_DOUBLE_EQ(mode[0], 10.0);
  EXPECT_DOUBLE_EQ(mode[2], 30.0);
  // Clipped at the corner: only the 2×2 in-image pixels.
  EXPECT_DOUBLE_EQ(sample_at(img, 0, 0, 1, SampleStat::Mean)[0], 10.0);
  EXPECT_THROW(sample_at(img, 20, 0, 1, SampleStat::Mean), InputError);
  EXPECT_THROW(sample_at(img, -1, 3, 1, SampleStat::Mean), InputError);
  EXPECT_THROW(sample_at(img, 3, 3, 51, SampleStat::Mean), InputError);
  ColourSet set;
  set.samples.clear();
  add_sample(set, ColourClass::Line, {1, 2, 3}, false);
  add_sample(set, ColourClass::Line, {4, 5, 6}, false);
  add_sample(set, ColourClass::Line, {7, 8, 9}, true);
  ASSERT_EQ(set.samples.size(), 1u);
  EXPECT_EQ(set.samples[0].bgr[0], 7.0);
}
