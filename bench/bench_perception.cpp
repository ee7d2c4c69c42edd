// Full perception of a frame (classify, blobs, shapes, targets) beside the
// OpenCV chain a tutorial reader would write (BGR→HSV, inRange for split-hue
// red and for green, 3×3 opening, connectedComponentsWithStats, findContours),
// on the same rendered frames of the dark arena at three sizes. Each benchmark
// checks its result: both pipelines must see at least one target blob.
// BM_LensImage / BM_LensPoints: perception of frames rendered through a
// webcam-like lens (k1 = -0.25, k2 = 0.08), undistorting the image first or
// only the points it measures (perception.h, LensCorrection); each must find
// targets with distances on them.
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/arena_generator.h"
#include "sim/frame_sampler.h"
#include "vision/camera_model.h"
#include "vision/perception.h"

using namespace robocop;

namespace {

struct Frames {
  std::vector<cv::Mat> bgr;
  vision::CameraModel camera;
};

constexpr double kWebcamK1 = -0.25, kWebcamK2 = 0.08;  // a typical webcam's barrel distortion

// Eight frames of generated dark arenas (ambient 0.1, distractors on) with
// targets on at least 1 % of the pixels, rendered at w×h (through the webcam
// lens when `lens`).
const Frames& frames(int w, int h, bool lens = false) {
  static std::vector<std::pair<std::pair<int, bool>, Frames>> cache;
  for (auto& [key, f] : cache)
    if (key == std::pair{w, lens}) return f;
  std::optional<robot::CameraParams> webcam;
  if (lens) {
    webcam.emplace();
    webcam->k1 = kWebcamK1;
    webcam->k2 = kWebcamK2;
  }
  constexpr double kMaxYawDeg = 35.0;  // [deg] the camera faces along the line ± up to this
  Frames f;
  std::uint64_t seed = 11;
  while (f.bgr.size() < 8) {
    sim::GeneratorOptions go;
    go.ambient = 0.1;
    const std::uint64_t arena_seed = seed++;
    sim::FrameSampler sampler(sim::generate_arena(arena_seed, go), {w, h, kMaxYawDeg, seed, webcam});
    for (int tries = 0; tries < 40 && f.bgr.size() < 8; ++tries) {
      sim::SampledFrame frame;
      sampler.next(frame);
      if (frame.target_pixels() > w * h / 100) f.bgr.push_back(frame.bgr);
    }
    f.camera = vision::camera_model_of(sampler.robot());
  }
  cache.emplace_back(std::pair{w, lens}, std::move(f));
  return cache.back().second;
}

void BM_Perception(benchmark::State& state, int w, int h) {
  const Frames& f = frames(w, h);
  vision::PerceptionOptions po;
  po.targets.min_area = std::max(1, static_cast<int>(60.0 * w * h / (640.0 * 480.0)));
  vision::Perception perception(vision::default_colours(), f.camera, po);
  std::size_t i = 0, blobs = 0, runs = 0, all_blobs = 0;
  for (auto _ : state) {
    const auto t = perception.process(f.bgr[i++ % f.bgr.size()]);
    benchmark::DoNotOptimize(t.data());
    runs += perception.segmenter().runs_found();
    all_blobs += perception.segmenter().blobs_found();
    blobs += perception.blobs_of(vision::ColourClass::Criminal).size() +
             perception.blobs_of(vision::ColourClass::Hostage).size();
  }
  if (blobs == 0) state.SkipWithError("perception found no target blobs");
  state.SetItemsProcessed(state.iterations());
  state.counters["runs"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kAvgIterations);
  state.counters["blobs"] = benchmark::Counter(static_cast<double>(all_blobs), benchmark::Counter::kAvgIterations);
  state.counters["px_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * w * h, benchmark::Counter::kIsRate);
}

// Perception of the webcam-lens frames with the distortion undone as `how` says.
void BM_Lens(benchmark::State& state, int w, int h, vision::LensCorrection how) {
  const Frames& f = frames(w, h, true);
  cv::setNumThreads(1);  // one core, as the OpenCV chain: cv::remap would spread over them
  vision::PerceptionOptions po;
  po.targets.min_area = std::max(1, static_cast<int>(60.0 * w * h / (640.0 * 480.0)));
  po.lens = how;
  vision::Perception perception(vision::default_colours(), f.camera, po);
  std::size_t i = 0, ranged = 0, runs = 0, blobs = 0;
  for (auto _ : state) {
    const auto t = perception.process(f.bgr[i++ % f.bgr.size()]);
    benchmark::DoNotOptimize(t.data());
    for (const vision::Target& target : t) ranged += target.distance_m > 0.0;
    runs += perception.segmenter().runs_found();
    blobs += perception.segmenter().blobs_found();
  }
  if (ranged == 0) state.SkipWithError("no target with a distance through the lens");
  state.SetItemsProcessed(state.iterations());
  state.counters["targets"] = benchmark::Counter(static_cast<double>(ranged), benchmark::Counter::kAvgIterations);
  state.counters["runs"] = benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kAvgIterations);
  state.counters["blobs"] = benchmark::Counter(static_cast<double>(blobs), benchmark::Counter::kAvgIterations);
}

void BM_OpenCVChain(benchmark::State& state, int w, int h) {
  const Frames& f = frames(w, h);
  cv::setNumThreads(1);
  cv::Mat hsv, red1, red2, red, green, kernel = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::Mat labels, stats, centroids;
  std::vector<std::vector<cv::Point>> contours;
  std::size_t i = 0, blobs = 0;
  for (auto _ : state) {
    const cv::Mat& bgr = f.bgr[i++ % f.bgr.size()];
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::inRange(hsv, cv::Scalar(0, 120, 30), cv::Scalar(10, 255, 255), red1);
    cv::inRange(hsv, cv::Scalar(170, 120, 30), cv::Scalar(180, 255, 255), red2);
    cv::bitwise_or(red1, red2, red);
    cv::inRange(hsv, cv::Scalar(45, 120, 30), cv::Scalar(75, 255, 255), green);
    for (cv::Mat* m : {&red, &green}) {
      cv::morphologyEx(*m, *m, cv::MORPH_OPEN, kernel);
      const int n = cv::connectedComponentsWithStats(*m, labels, stats, centroids, 8, CV_32S);
      cv::findContours(*m, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
      blobs += static_cast<std::size_t>(n - 1);
      benchmark::DoNotOptimize(contours.data());
    }
  }
  if (blobs == 0) state.SkipWithError("the OpenCV chain found no target blobs");
  state.SetItemsProcessed(state.iterations());
  state.counters["px_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * w * h, benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{640, 480}, std::pair{1280, 960}}) {
    const std::string size = std::to_string(w) + "x" + std::to_string(h);
    benchmark::RegisterBenchmark(("BM_Perception/" + size).c_str(), BM_Perception, w, h);
    benchmark::RegisterBenchmark(("BM_OpenCVChain/" + size).c_str(), BM_OpenCVChain, w, h);
    benchmark::RegisterBenchmark(("BM_LensImage/" + size).c_str(), BM_Lens, w, h, vision::LensCorrection::Image);
    benchmark::RegisterBenchmark(("BM_LensPoints/" + size).c_str(), BM_Lens, w, h, vision::LensCorrection::Points);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
