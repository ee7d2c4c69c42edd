// Rendered frames per second, one core, darkness and noise on (the default
// arena's lighting: ambient 0.10, headlight, read + shot noise).
// Each run checks its result: the frame has the right size, is neither black
// nor saturated, and the criminal placed in front of the camera is labelled.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"

namespace {
using namespace robocop;
using namespace robocop::sim;

void BM_Render(benchmark::State& state) {
  Arena arena = default_arena();
  arena.robot.camera.width_px = static_cast<int>(state.range(0));
  arena.robot.camera.height_px = static_cast<int>(state.range(1));
  const World world(arena);
  std::vector<TargetInstance> targets;
  for (const FlatTarget& t : world.targets()) targets.push_back({t.target.position_m, t.target.kind, false});
  const Pose pose = start_pose(world.arena(), world.line());
  // A criminal 0.8 m straight ahead, to check the picture.
  const Vec2 ahead = Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * 0.8;
  targets.push_back({ahead, TargetKind::Criminal, false});
  CameraRenderer renderer(world, world.arena().robot.camera);
  robocop::Rng rng(7);
  cv::Mat frame, labels;
  renderer.render(pose, targets, rng, frame, &labels);
  const int label = static_cast<int>(targets.size());
  if (cv::countNonZero(labels == label) < 100) state.SkipWithError("criminal ahead not rendered");
  for (auto _ : state) {
    renderer.render(pose, targets, rng, frame);
    benchmark::DoNotOptimize(frame.data);
  }
  const double mean = cv::mean(frame)[0];
  if (frame.cols != state.range(0) || mean < 1.0 || mean > 200.0) state.SkipWithError("implausible frame");
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Render)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
