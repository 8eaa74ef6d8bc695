#include "firmware/app/can_telemetry.hpp"

#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"

namespace twip::app {

void CanTelemetry::send(const hal::CanFrame& frame) {
  if (bus_.send(frame) != hal::CanResult::kOk) ++failed_sends_;
}

void CanTelemetry::publish_trace(const ControlOutput& output) {
  if (!params_.trace) return;
  send(protocol::encode_trace_reference(output));
  send(protocol::encode_trace_estimate(output));
  send(protocol::encode_trace_position(output));
  send(protocol::encode_trace_yaw(output));
  send(protocol::encode_trace_command(output));
}

void CanTelemetry::publish(uint32_t tick, const ControlOutput& output, const hal::LoopTiming& timing) {
  if (params_.every_ticks == 0 || tick % params_.every_ticks != 0) return;
  send(protocol::encode_telemetry_state(output));
  send(protocol::encode_telemetry_torque(output));
  send(protocol::encode_telemetry_timing(timing));
}

}  // namespace twip::app
