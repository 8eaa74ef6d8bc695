// The firmware app's CanSimpleMotors (firmware/app) fed a sequence of frames, with a
// collect() (one tick) after any frame whose flags byte has bit 7 set. Properties: a frame
// the receiver does not take (malformed or not ours) leaves its state as it was, only
// counted; what collect() hands the control loop is always finite.
#include <cmath>

#include "firmware/app/cansimple_motors.hpp"
#include "fuzz_input.hpp"

using namespace twip;

namespace {

struct NullBus final : hal::CanBus {
  hal::CanResult send(const hal::CanFrame&) override { return hal::CanResult::kOk; }
  hal::CanResult receive(hal::CanFrame&, uint32_t) override { return hal::CanResult::kTimeout; }
  hal::CanErrorStatus error_status() const override { return {}; }
};

using Motors = app::CanSimpleMotors<NullBus>;

bool same_samples(const std::array<WheelSample, kWheelCount>& a, const std::array<WheelSample, kWheelCount>& b) {
  for (size_t w = 0; w < kWheelCount; ++w) {
    if (a[w].count != b[w].count || a[w].fresh != b[w].fresh || a[w].driver_fault != b[w].driver_fault) return false;
    if (a[w].velocity_radps != b[w].velocity_radps) return false;
  }
  return true;
}

// Everything observable of a receiver's state, read on copies so that the receiver is untouched.
bool same_state(const Motors& a, const Motors& b) {
  Motors ca = a, cb = b;
  if (ca.closed_loop() != cb.closed_loop()) return false;
  // Two ticks: the second shows the heartbeat age and the latched samples after freshness is consumed.
  for (int tick = 0; tick < 2; ++tick)
    if (!same_samples(ca.collect(), cb.collect())) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  NullBus bus;
  Motors motors(bus, app::CanSimpleMotorsParams{});
  while (!in.empty()) {
    const bool tick_after = (in.u8() & 0x80u) != 0;
    // The flags byte was consumed above; the frame reads its own (a frame is 15 bytes here).
    const hal::CanFrame f = in.frame();
    const Motors before = motors;
    const uint32_t malformed = motors.malformed_frames();
    const app::FrameUse use = motors.accept(f);
    namespace od = protocol::odrive;
    // A heartbeat holding a value its generation does not define is the documented
    // exception: the receiver refuses that driver (a wrong-generation driver), so it faults.
    const bool refused = use == app::FrameUse::kMalformed && od::cmd_of(f.id) == static_cast<uint8_t>(od::Cmd::kHeartbeat) &&
                         od::decode_heartbeat(f, od::node_of(f.id), app::CanSimpleMotorsParams{}.generation).error ==
                             protocol::DecodeError::kBadValue;
    if (refused) {
      Motors after = motors;
      const auto s = after.collect();
      TWIP_FUZZ_CHECK(s[0].driver_fault || s[1].driver_fault);
    } else if (use != app::FrameUse::kTaken) {
      TWIP_FUZZ_CHECK(same_state(before, motors));
      TWIP_FUZZ_CHECK(motors.malformed_frames() == malformed + (use == app::FrameUse::kMalformed ? 1u : 0u));
    } else {
      TWIP_FUZZ_CHECK(motors.malformed_frames() == malformed);
    }
    if (tick_after) {
      for (const WheelSample& s : motors.collect()) TWIP_FUZZ_CHECK(std::isfinite(s.velocity_radps));
    }
  }
  return 0;
}
