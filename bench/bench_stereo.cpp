// Stereo ranging of a frame pair (stereo::StereoRanger: both frames
// perceived, the targets matched, each disparity refined by block matching,
// triangulated) beside perceiving the same two frames alone (two
// vision::Perception, as a stereo robot without stereo ranging would), on
// the pairs `robocop stereo-eval` measures (eval/stereo_eval.h: three
// cylinders at 0.5–3.5 m per pair, 640×480, a 6 cm baseline). What stereo adds
// is BM_Stereo − BM_PerceptionPair; the /calibrated pair runs a rig that is
// not rectified already (rig_of below). Each benchmark checks its result: the
// perception must find targets in both frames, the ranger must range them.
// One thread, as the perception benchmarks (cv::remap of the frames and
// patches would spread over the cores).
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "eval/stereo_eval.h"
#include "stereo/triangulation.h"
#include "vision/colour_model.h"

using namespace robocop;

namespace {

constexpr int kPairs = 8;

const eval::StereoPairFrames& pairs(int w, int h) {
  static eval::StereoPairFrames cached = [&] {
    eval::StereoEvalOptions o;
    o.width_px = w;
    o.height_px = h;
    o.seed = 2;
    return eval::render_stereo_pairs(o, kPairs);
  }();
  return cached;
}

// The rig as rendered (`general` false: already rectified, patches are views
// of the frames), or nudged off it (0.05° of verge, a trace of lens
// distortion) so that every patch and point goes through the rectifying maps
// as a calibrated real rig's do (and each frame is undistorted before it is
// perceived), at the same cost and to within a fraction of a pixel of the
// same answer.
stereo::StereoCalibration rig_of(const eval::StereoPairFrames& f, bool general) {
  stereo::StereoCalibration rig = f.rig;
  if (general) {
    constexpr double kNudgeRad = 0.05 * 3.14159265358979 / 180.0, kNudgeK1 = 1e-4;
    rig.r = stereo::rig_rotation(kNudgeRad, 0.0, 0.0);
    rig.d_left[0] = rig.d_right[0] = kNudgeK1;
  }
  return rig;
}

// The camera model of one side of the rig, as StereoRanger makes it.
vision::CameraModel model_of(const eval::StereoPairFrames& f, const stereo::StereoCalibration& rig, bool right) {
  robot::RobotDescription robot = f.robot;
  robot.camera = stereo::camera_of_side(rig, right, robot.camera);
  return vision::camera_model_of(robot);
}

void BM_PerceptionPair(benchmark::State& state, int w, int h, bool general) {
  cv::setNumThreads(1);
  const eval::StereoPairFrames& f = pairs(w, h);
  const stereo::StereoCalibration rig = rig_of(f, general);
  vision::Perception left(vision::default_colours(), model_of(f, rig, false)),
      right(vision::default_colours(), model_of(f, rig, true));
  std::size_t i = 0, found = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.left.size();
    const auto l = left.process(f.left[k]);
    const auto r = right.process(f.right[k]);
    benchmark::DoNotOptimize(l.data());
    benchmark::DoNotOptimize(r.data());
    found += l.size() + r.size();
  }
  if (found == 0) state.SkipWithError("perception found no targets in the pairs");
  state.SetItemsProcessed(state.iterations());
  state.counters["targets"] = benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
}

void BM_Stereo(benchmark::State& state, int w, int h, bool general) {
  cv::setNumThreads(1);
  const eval::StereoPairFrames& f = pairs(w, h);
  stereo::StereoRanger ranger(rig_of(f, general), f.robot, vision::default_colours());
  if (ranger.rig().identity() == general) state.SkipWithError("the rig is not of the kind benchmarked");
  std::size_t i = 0, found = 0, ranged = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % f.left.size();
    const auto t = ranger.process(f.left[k], f.right[k]);
    benchmark::DoNotOptimize(t.data());
    found += t.size();
    for (const stereo::RangedTarget& r : t) ranged += r.ranged;
  }
  if (ranged == 0 || 10 * ranged < 9 * found) state.SkipWithError("the ranger ranged under 90 % of the targets found");
  state.SetItemsProcessed(state.iterations());
  state.counters["ranged"] = benchmark::Counter(static_cast<double>(ranged), benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("BM_PerceptionPair/640x480", BM_PerceptionPair, 640, 480, false);
  benchmark::RegisterBenchmark("BM_PerceptionPair/640x480/calibrated", BM_PerceptionPair, 640, 480, true);
  benchmark::RegisterBenchmark("BM_Stereo/640x480", BM_Stereo, 640, 480, false);
  benchmark::RegisterBenchmark("BM_Stereo/640x480/calibrated", BM_Stereo, 640, 480, true);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
