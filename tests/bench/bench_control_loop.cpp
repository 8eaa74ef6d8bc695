// ns per ControlLoop::step for each controller (issue 3 target: under 1 us per tick).
//   cmake --build <build> --target bench_control_loop && <build>/tests/bench/bench_control_loop
// The frames are computed before timing: a swaying, rolling robot with sensor noise, every
// sample fresh, so each tick runs the whole chain in BALANCE (EKF windows close every 20 ticks).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/loop/control_loop.hpp"

namespace {

std::vector<twip::SensorFrame> make_frames(int n) {
  std::vector<twip::SensorFrame> frames(static_cast<std::size_t>(n));
  uint32_t lcg = 1u;
  auto noise = [&lcg] {  // uniform in [-1, 1)
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<float>(lcg >> 8) / 8388608.0f - 1.0f;
  };
  for (int k = 0; k < n; ++k) {
    const float t = 0.001f * static_cast<float>(k);
    const float th = 0.05f * std::sin(3.0f * t);
    twip::SensorFrame& f = frames[static_cast<std::size_t>(k)];
    f.imu.gyro_radps = {0.0f, 0.15f * std::cos(3.0f * t) + 0.01f * noise(), 0.0f};
    f.imu.accel_mps2 = {-9.8f * std::sin(th) + 0.2f * noise(), 0.0f, 9.8f * std::cos(th)};
    f.imu.fresh = true;
    for (auto& w : f.wheel) {
      w.count = static_cast<int32_t>(400.0f * t);
      w.velocity_radps = 0.3f + 0.05f * noise();
      w.fresh = true;
    }
  }
  return frames;
}

void bench_step(benchmark::State& state, twip::ControllerKind kind) {
  static const std::vector<twip::SensorFrame> frames = make_frames(4096);
  twip::ControlLoop loop{twip::ControlLoop::Params{}};
  twip::Command cmd;
  cmd.controller = kind;
  cmd.target_speed_mps = 0.2f;
  for (int i = 0; i < 20; ++i) loop.step(frames[0], cmd);
  cmd.request = twip::ModeRequest::kArm;
  loop.step(frames[0], cmd);
  cmd.request = twip::ModeRequest::kNone;
  std::size_t k = 0;
  bool balancing = true;
  for (auto _ : state) {
    const twip::ControlOutput out = loop.step(frames[k], cmd);
    benchmark::DoNotOptimize(out);
    balancing = balancing && out.telemetry.mode == twip::Mode::kBalance;
    k = (k + 1) & (frames.size() - 1);
  }
  if (!balancing) state.SkipWithError("the loop left BALANCE: the timing is not of the full chain");
}

// One benchmark per kind of the controller table: bench_step/lqr, bench_step/smc, ...
const bool registered = [] {
  for (const twip::ControllerKindRow& row : twip::kControllerKinds)
    benchmark::RegisterBenchmark((std::string("bench_step/") + row.name).c_str(), bench_step, row.kind);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
