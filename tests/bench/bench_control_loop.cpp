// ns per ControlLoop::step for each controller (issue 3 target: under 1 us per tick).
//   cmake --build <build> --target bench_control_loop && <build>/tests/bench/bench_control_loop
// The frames are computed before timing: a swaying, rocking robot holding its place with sensor
// noise, every sample fresh, so each tick runs the whole chain in BALANCE (EKF windows close every 20 ticks),
// after a still boot that passes the IMU standstill calibration.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/loop/control_loop.hpp"

namespace {

// Two whole periods of the sway in the n frames, so the stream loops without a jump; the body
// sways +-0.05 rad and the wheels rock +-0.2 rad (counts_per_rev 8192) about a held position.
std::vector<twip::SensorFrame> make_frames(int n) {
  std::vector<twip::SensorFrame> frames(static_cast<std::size_t>(n));
  uint32_t lcg = 1u;
  auto noise = [&lcg] {  // uniform in [-1, 1)
    lcg = lcg * 1664525u + 1013904223u;
    return static_cast<float>(lcg >> 8) / 8388608.0f - 1.0f;
  };
  const float w = 2.0f * 6.2831853f / (0.001f * static_cast<float>(n));  // rad/s
  for (int k = 0; k < n; ++k) {
    const float t = 0.001f * static_cast<float>(k);
    const float th = 0.05f * std::sin(w * t);
    twip::SensorFrame& f = frames[static_cast<std::size_t>(k)];
    f.imu.gyro_radps = {0.0f, 0.05f * w * std::cos(w * t) + 0.01f * noise(), 0.0f};
    f.imu.accel_mps2 = {-9.8f * std::sin(th) + 0.2f * noise(), 0.0f, 9.8f * std::cos(th)};
    f.imu.fresh = true;
    for (auto& wheel : f.wheel) {
      wheel.count = static_cast<int32_t>(std::lround(0.2f * std::sin(w * t) * 8192.0f / 6.2831853f));
      wheel.velocity_radps = 0.2f * w * std::cos(w * t) + 0.05f * noise();
      wheel.fresh = true;
    }
  }
  return frames;
}

void bench_step(benchmark::State& state, twip::ControllerKind kind) {
  static const std::vector<twip::SensorFrame> frames = make_frames(4096);
  twip::ControlLoop loop{twip::ControlLoop::Params{}};
  twip::Command cmd;
  cmd.controller = kind;
  // Boot on a still robot until the IMU standstill calibration lets it arm, then arm.
  twip::SensorFrame still = frames[0];
  still.imu.gyro_radps = {0.0f, 0.0f, 0.0f};
  still.imu.accel_mps2 = {0.0f, 0.0f, 9.8f};
  for (int i = 0; i < 5000 && !loop.step(still, cmd).telemetry.arm_ready; ++i) {
  }
  cmd.request = twip::ModeRequest::kArm;
  loop.step(still, cmd);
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
