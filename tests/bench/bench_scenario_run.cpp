// In-process scenario run speed: run_scenario with scenario_controller (the firmware in the
// loop, as twip-sim and a parameter sweep run it), no log, on sim_host/scenarios/paper-sine
// for 30 s simulated, per controller. Reports control ticks per wall second on one core.
//   build/<dir>/tests/bench/bench_scenario_run   (from the repository root)

#include <benchmark/benchmark.h>

#include <string>

#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace {

using namespace twip::sim;

void run(benchmark::State& bench, ControllerChoice controller) {
  Scenario s = load_scenario("sim_host/scenarios/paper-sine.toml");
  s.controller = controller;
  s.run.duration_s = 30.0;
  int64_t ticks = 0;
  for (auto _ : bench) {
    const RunResult r = run_scenario(s, scenario_controller(s), nullptr);
    ticks += r.ticks + r.held_ticks;
    benchmark::DoNotOptimize(r.end_x_m);
  }
  bench.counters["ticks_per_s"] = benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
}

// One benchmark per kind of the controller table: run/lqr, run/smc, ...
const bool registered = [] {
  for (const twip::ControllerKindRow& row : twip::kControllerKinds)
    benchmark::RegisterBenchmark((std::string("run/") + row.name).c_str(), run, ControllerChoice{row.kind})
        ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
