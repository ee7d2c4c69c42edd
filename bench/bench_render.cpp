// Rendered frames per CPU-second, one core, darkness and noise on (the
// default arena's lighting: ambient 0.10, headlight, read + shot noise), for
// the simulation's renderer (camera_renderer.h) and, interleaved frame by
// frame in the same benchmark, the reference renderer (reference_renderer.h):
// on a shared, noisy machine their ratio is the figure that counts.
// Each run checks its result: the frame has the right size, is neither black
// nor saturated, the criminal placed in front of the camera is labelled, and
// the two renderers' noise-free frames agree within ±1 level.
#include <benchmark/benchmark.h>

#include <time.h>

#include <opencv2/core.hpp>

#include "sim/arena_generator.h"
#include "sim/camera_renderer.h"
#include "sim/reference_renderer.h"

namespace {
using namespace robocop;
using namespace robocop::sim;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Scene {
  explicit Scene(int w, int h) : arena(default_arena()) {
    arena.robot.camera.width_px = w;
    arena.robot.camera.height_px = h;
    world.emplace(arena);
    for (const FlatTarget& t : world->targets()) targets.push_back({t.target.position_m, t.target.kind, false});
    pose = start_pose(world->arena(), world->line());
    // A criminal 0.8 m straight ahead, to check the picture.
    targets.push_back({Vec2{pose.x_m, pose.y_m} + unit(pose.theta_rad) * 0.8, TargetKind::Criminal, false});
  }
  Arena arena;
  std::optional<World> world;
  std::vector<TargetInstance> targets;
  Pose pose;
};

template <class Renderer>
bool plausible(Renderer& r, const Scene& s, benchmark::State& state) {
  robocop::Rng rng(7);
  cv::Mat frame, labels;
  r.render(s.pose, s.targets, rng, frame, &labels);
  const double mean = cv::mean(frame)[0];
  if (cv::countNonZero(labels == static_cast<int>(s.targets.size())) < 100) {
    state.SkipWithError("criminal ahead not rendered");
    return false;
  }
  if (frame.cols != state.range(0) || mean < 1.0 || mean > 200.0) {
    state.SkipWithError("implausible frame");
    return false;
  }
  return true;
}

// The share of values of the two renderers' noise-free frames more than 1 level apart.
double disagreement(const Scene& noisy) {
  Arena quiet = noisy.arena;
  quiet.lighting.read_noise_dn = 0.0;
  quiet.lighting.shot_noise_gain = 0.0;
  const World world(quiet);
  CameraRenderer fast(world, quiet.robot.camera);
  ReferenceRenderer reference(world, quiet.robot.camera);
  robocop::Rng r1(1), r2(1);
  cv::Mat a, b;
  fast.render(noisy.pose, noisy.targets, r1, a);
  reference.render(noisy.pose, noisy.targets, r2, b);
  return share_beyond(a, b, 1);
}

void BM_Render(benchmark::State& state) {
  const Scene s(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  CameraRenderer fast(*s.world, s.arena.robot.camera);
  ReferenceRenderer reference(*s.world, s.arena.robot.camera);
  if (!plausible(fast, s, state) || !plausible(reference, s, state)) return;
  const double apart = disagreement(s);
  // The renderers' contract (camera_renderer.h): within ±1 level on 99.9 % of values.
  if (apart > 0.001) return state.SkipWithError("the renderers differ by more than 1 level on over 0.1 % of values");
  robocop::Rng rng(7);
  cv::Mat frame;
  double fast_s = 0.0, reference_s = 0.0;
  for (auto _ : state) {
    const double t0 = thread_cpu_s();
    fast.render(s.pose, s.targets, rng, frame);
    benchmark::DoNotOptimize(frame.data);
    const double t1 = thread_cpu_s();
    reference.render(s.pose, s.targets, rng, frame);
    benchmark::DoNotOptimize(frame.data);
    reference_s += thread_cpu_s() - t1;
    fast_s += t1 - t0;
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["fast_fps_cpu"] = frames / fast_s;
  state.counters["reference_fps_cpu"] = frames / reference_s;
  state.counters["speedup"] = reference_s / fast_s;
  state.counters["share_beyond_1_level"] = apart;
}
BENCHMARK(BM_Render)->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);

}  // namespace
