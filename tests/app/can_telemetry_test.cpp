// CanTelemetry's decimation: its period is held in seconds and counted in ticks of its dt.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "firmware/app/can_telemetry.hpp"

namespace {

struct CountingBus final : twip::hal::CanBus {
  std::vector<uint32_t> sent_at;  // the tick of each frame sent
  uint32_t tick = 0;
  twip::hal::CanResult send(const twip::hal::CanFrame&) override {
    sent_at.push_back(tick);
    return twip::hal::CanResult::kOk;
  }
  twip::hal::CanResult receive(twip::hal::CanFrame&, uint32_t) override { return twip::hal::CanResult::kTimeout; }
  twip::hal::CanErrorStatus error_status() const override { return {}; }
};

}  // namespace

TEST_CASE("GIVEN the 0.01 s telemetry period at 1 kHz and at 500 Hz THEN the frame sets go out every 0.01 s at either rate") {
  for (const float dt : {0.001f, 0.002f}) {
    CAPTURE(dt);
    twip::app::CanTelemetryParams p;
    p.dt_s = dt;
    REQUIRE(p.validate() == nullptr);
    CountingBus bus;
    twip::app::CanTelemetryT<CountingBus> telemetry(bus, p);
    CHECK(telemetry.every_ticks() == static_cast<uint32_t>(std::lround(0.01f / dt)));
    // WHEN 0.1 s of ticks publish
    const auto ticks = static_cast<uint32_t>(std::lround(0.1f / dt));
    for (bus.tick = 0; bus.tick < ticks; ++bus.tick)
      telemetry.publish(bus.tick, twip::ControlOutput{}, twip::hal::LoopTiming{});
    // THEN ten sets of three frames went out, the second 0.01 s after the first
    REQUIRE(bus.sent_at.size() == 30u);
    CHECK(static_cast<float>(bus.sent_at[3] - bus.sent_at[0]) * dt == doctest::Approx(0.01f));
  }
}

TEST_CASE("a telemetry period under half a tick is refused by name") {
  twip::app::CanTelemetryParams p;
  p.period_s = 0.0004f;
  CHECK(std::string(p.validate()) == "period_s");
  p = {};
  p.period_s = NAN;
  CHECK(std::string(p.validate()) == "period_s");
  p = {};
  p.dt_s = -0.001f;
  CHECK(std::string(p.validate()) == "dt_s");
}
