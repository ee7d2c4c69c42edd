// A whole default mission (4 rooms) driven by the oracle, as a multiple of
// real time: with the camera rendered at 30 Hz (what a vision controller
// needs) and without rendering. Checks the run finished with full points.
#include <benchmark/benchmark.h>

#include "sim/arena_generator.h"
#include "sim/oracle_controller.h"

namespace {
using namespace robocop::sim;

void BM_DefaultMission(benchmark::State& state) {
  const Arena arena = default_arena();
  double sim_s = 0.0;
  for (auto _ : state) {
    SimOptions options;
    options.render = state.range(0) != 0;
    Simulation sim(arena, options);
    OracleController oracle(sim);
    DirectActuation actuation;
    const RunResult r = sim.run(oracle, actuation);
    if (!r.outcome.finished || r.outcome.criminals_down != r.outcome.criminals_total ||
        r.outcome.hostages_harmed != 0 || r.outcome.collisions != 0)
      state.SkipWithError("oracle did not score full points");
    sim_s += r.outcome.sim_time_s;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DefaultMission)->ArgName("camera30hz")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
