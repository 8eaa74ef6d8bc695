#pragma once
// Telemetry onto the CAN bus (hal::TelemetrySink): the scaled state/torque/timing frames
// and the operator status frames (arm state, heading, yaw rate, link rejections) every
// period_s (in ticks of dt_s, derived once), and, for lockstep host-in-the-loop, the
// full-resolution trace frames every tick. A send that fails is counted, never retried (the loop must not wait).

#include <cmath>
#include <cstdint>

#include "firmware/loop/param_checks.hpp"
#include "firmware/loop/ticks.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "hal/can_bus.hpp"
#include "hal/telemetry_sink.hpp"

namespace twip::app {

struct CanTelemetryParams {
  float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, the tick publish() is called at
  float period_s = 0.01f;  // s between telemetry sets (100 Hz keeps a 1 Mbit/s bus ~10 % busy)
  bool trace = false;      // full-resolution trace frames every tick (not for a 1 Mbit/s bus)

  // nullptr, or the bad field ("period_s": under half a tick of dt_s, or over an hour).
  const char* validate() const {
    if (!positive_finite(dt_s)) return "dt_s";
    if (!(period_s <= 3600.0f) || ticks_of(period_s, dt_s) == 0) return "period_s";
    return nullptr;
  }
};

template <typename Bus>
class CanTelemetryT final : public hal::TelemetrySink {
 public:
  using Params = CanTelemetryParams;

  CanTelemetryT(Bus& bus, const Params& params)
      : bus_(bus), params_(params), every_ticks_(ticks_of(params.period_s, params.dt_s)) {}

  uint32_t every_ticks() const { return every_ticks_; }  // period_s in ticks (0, none, for bad params)

  // The trace part: call before the tick's torque commands, so that a time master that
  // waits for the torques has the trace of the same tick.
  void publish_trace(const ControlOutput& output) {
    if (!params_.trace) return;
    send(protocol::encode_trace_reference(output));
    send(protocol::encode_trace_estimate(output));
    send(protocol::encode_trace_position(output));
    send(protocol::encode_trace_yaw(output));
    send(protocol::encode_trace_command(output));
  }

  // The scaled frames (decimated); the trace is separate, see publish_trace().
  void publish(uint32_t tick, const ControlOutput& output, const hal::LoopTiming& timing) override {
    if (!due(tick)) return;
    send(protocol::encode_telemetry_state(output));
    send(protocol::encode_telemetry_torque(output));
    send(protocol::encode_telemetry_timing(timing));
  }

  // The operator status frames, decimated like publish().
  void publish_status(uint32_t tick, const protocol::TelemetryStatus& status) {
    if (!due(tick)) return;
    send(protocol::encode_telemetry_status(status));
    send(protocol::encode_telemetry_link(status.link));
  }

  uint32_t failed_sends() const { return failed_sends_; }

 private:
  bool due(uint32_t tick) const { return every_ticks_ != 0 && tick % every_ticks_ == 0; }
  void send(const hal::CanFrame& frame) {
    if (bus_.send(frame) != hal::CanResult::kOk) ++failed_sends_;
  }

  Bus& bus_;
  Params params_;
  uint32_t every_ticks_;  // period_s in ticks of dt_s, derived once
  uint32_t failed_sends_ = 0;
};

using CanTelemetry = CanTelemetryT<hal::CanBus>;

}  // namespace twip::app
