#pragma once
// Full-resolution telemetry for lockstep host-in-the-loop runs: the loop's reference,
// estimates and torque demand as float32, so the time master's run log holds the very
// floats the in-process run logs (the scaled int16 telemetry frames cannot). Five 8-byte
// frames, little-endian, sent every tick before the torque commands; not for a 1 Mbit/s
// bus (firmware/protocol/README.md, bus load):
//   0x116 position : 0-3 pos_m f32, 4-7 vel_mps f32 (the loop's own path estimate)
//   0x113 reference: 0-3 pos_ref_m f32, 4-7 vel_ref_mps f32
//   0x114 estimate : 0-3 theta_b_ref_rad f32, 4-7 alpha_hat_rad f32
//   0x115 command  : 0-3 tau_cmd_nm f32, 4 mode, 5 fault, 6 flags (bit 0 enable,
//                    bit 1 saturated, bit 2 tracking hold), 7 zero
//   0x117 yaw      : 0-3 yaw_rate_ref_radps f32, 4-7 yaw_rate_radps f32 (the estimate)
// NaN is carried as is (the trace shows what the loop computed); the decoder rejects only
// ids, lengths, flags and enum values it does not know.

#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"
#include "hal/types/control_output.hpp"

namespace twip::protocol {

struct TraceReference {
  float pos_ref_m = 0.0f;
  float vel_ref_mps = 0.0f;
};

struct TraceEstimate {
  float theta_b_ref_rad = 0.0f;
  float alpha_hat_rad = 0.0f;
};

struct TracePosition {
  float pos_m = 0.0f;
  float vel_mps = 0.0f;
};

struct TraceYaw {
  float yaw_rate_ref_radps = 0.0f;
  float yaw_rate_radps = 0.0f;
};

struct TraceCommand {
  float tau_cmd_nm = 0.0f;
  Mode mode = Mode::kBoot;
  FaultCode fault = FaultCode::kNone;
  bool enable = false;
  bool saturated = false;
  bool tracking_hold = false;  // the runaway monitor's controlled stop (Telemetry::tracking_hold)
};

hal::CanFrame encode_trace_reference(const ControlOutput& output);
hal::CanFrame encode_trace_estimate(const ControlOutput& output);
hal::CanFrame encode_trace_command(const ControlOutput& output);
hal::CanFrame encode_trace_position(const ControlOutput& output);
hal::CanFrame encode_trace_yaw(const ControlOutput& output);

Decoded<TraceReference> decode_trace_reference(const hal::CanFrame& frame);
Decoded<TraceEstimate> decode_trace_estimate(const hal::CanFrame& frame);
Decoded<TraceCommand> decode_trace_command(const hal::CanFrame& frame);
Decoded<TracePosition> decode_trace_position(const hal::CanFrame& frame);
Decoded<TraceYaw> decode_trace_yaw(const hal::CanFrame& frame);

}  // namespace twip::protocol
